<!-- expect: hexahedron 0 (nodes 0 3 2 1 4 7 6 5) is inverted or degenerate -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0  0 0 1  1 0 1  1 1 1  0 1 1" hexahedra="0 3 2 1 4 7 6 5"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <HexahedronFEMForceField name="fem" youngModulus="1e5" poissonRatio="0.3"/>
</Node>
