<!-- expect: is not an axis-aligned box -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0  0 0 1  1 0 1  1.2 1 1  0 1 1" hexahedra="0 1 2 3 4 5 6 7"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <HexahedralFEMForceField name="fem" youngModulus="1e5" poissonRatio="0.3"/>
</Node>
