<!-- expect: has 2 points; set index to the hand's point -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="hands" position="0 0 0  1 0 0"/>
  <Trajectory name="traj" times="0 1" positions="0 0 0  0.1 0 0"/>
  <HandController trajectory="@traj" stiffness="3e10"/>
</Node>
