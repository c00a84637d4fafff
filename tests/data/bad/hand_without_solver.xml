<!-- expect: a time-dependent component needs an ODE solver in its node or an ancestor -->
<Node name="root">
  <MechanicalObject name="hand" position="0 0 0"/>
  <Trajectory name="traj" times="0 1" positions="0 0 0  0.1 0 0"/>
  <HandController trajectory="@traj" stiffness="3e10"/>
</Node>
