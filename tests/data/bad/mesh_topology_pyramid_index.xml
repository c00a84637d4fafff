<!-- expect: pyramid 0 uses point 7 but there are 5 points -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0  0.5 0.5 1" pyramids="0 1 2 3 7"/>
  <MechanicalObject position="@mesh.position"/>
</Node>
