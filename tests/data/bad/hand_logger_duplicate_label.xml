<!-- expect: already records a hand labelled 'hand' (/root/a/controller); set a distinct label -->
<Node name="root">
  <HandForceLogger name="forces"/>
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Node name="a">
    <MechanicalObject name="hand" position="0 0 0"/>
    <Trajectory name="traj" times="0 1" positions="0 0 0  0.1 0 0"/>
    <HandController name="controller" trajectory="@traj" stiffness="3e10" label="hand"/>
  </Node>
  <Node name="b">
    <MechanicalObject name="hand" position="0 1 0"/>
    <Trajectory name="traj" times="0 1" positions="0 1 0  0.1 1 0"/>
    <HandController name="controller" trajectory="@traj" stiffness="3e10" label="hand"/>
  </Node>
</Node>
