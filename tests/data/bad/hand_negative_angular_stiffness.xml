<!-- expect: every stiffness must be > 0 -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="hand" template="Rigid3d" position="0 0 0 0 0 0 1"/>
  <UniformMass vertexMass="0.01"/>
  <Trajectory name="traj" template="Rigid3d" times="0 1" positions="0 0 0 0 0 0 1  0.1 0 0 0 0 0 1"/>
  <HandController template="Rigid3d" trajectory="@traj" stiffness="3e10" angularStiffness="1 -2 3"/>
</Node>
