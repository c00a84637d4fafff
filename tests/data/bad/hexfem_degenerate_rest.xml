<!-- expect: hexahedron 0 (nodes 0 1 2 3 0 5 6 7) is inverted or degenerate in the rest shape: det(dX/dxi) = 0 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0  0 0 1  1 0 1  1 1 1  0 1 1" hexahedra="0 1 2 3 0 5 6 7"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <HexahedronFEMForceField name="fem" youngModulus="1e5" poissonRatio="0.3"/>
</Node>
