<!-- expect: give the keyframes inline (times, positions) or in a file (filename), not both -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" filename="trajectory/two_hands.json" hand="left" times="0 1" positions="0 0 0  1 0 0"/>
</Node>
