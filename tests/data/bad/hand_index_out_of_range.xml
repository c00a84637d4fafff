<!-- expect: index 2 is out of range: /root/hands has 2 points -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="hands" position="0 0 0  1 0 0"/>
  <Trajectory name="traj" times="0 1" positions="0 0 0  0.1 0 0"/>
  <HandController trajectory="@traj" stiffness="3e10" index="2"/>
</Node>
