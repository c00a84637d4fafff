<!-- expect: has no tetrahedra (its hexahedra are split only on a RegularGridTopology, as SOFA does; use Hexa2TetraTopologicalMapping) -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0  0 0 1  1 0 1  1 1 1  0 1 1" hexahedra="0 1 2 3 4 5 6 7"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronFEMForceField name="fem" youngModulus="1e4" poissonRatio="0.3"/>
</Node>
