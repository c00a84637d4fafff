<!-- expect: the label 'left,right' would break the force log's CSV columns -->
<Node name="root">
  <HandForceLogger name="forces"/>
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="hand" position="0 0 0"/>
  <Trajectory name="traj" times="0 1" positions="0 0 0  0.1 0 0"/>
  <HandController trajectory="@traj" stiffness="3e10" label="left,right"/>
</Node>
