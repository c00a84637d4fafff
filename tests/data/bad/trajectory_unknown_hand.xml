<!-- expect: has no hand 'lefft' (it has: left, right); did you mean 'left'? -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" filename="trajectory/two_hands.json" hand="lefft"/>
</Node>
