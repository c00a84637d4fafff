<!-- expect: has no hexahedra -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1" tetrahedra="0 1 2 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <HexahedronFEMForceField name="fem" youngModulus="1e5" poissonRatio="0.3"/>
</Node>
