<!-- expect: no HandController records to this logger -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Node name="a">
    <MechanicalObject name="hand" position="0 0 0"/>
    <Trajectory name="traj" times="0 1" positions="0 0 0  0.1 0 0"/>
    <HandController name="controller" trajectory="@traj" stiffness="3e10"/>
  </Node>
  <Node name="elsewhere">
    <HandForceLogger name="forces"/>
  </Node>
</Node>
