<!-- expect: the mass matrix is not diagonal -->
<Node name="root">
  <EulerExplicitSolver/>
  <MechanicalObject position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <MeshTopology tetrahedra="0 1 2 3"/>
  <MeshMatrixMass massDensity="1"/>
</Node>
