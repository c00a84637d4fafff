<!-- expect: set stiffness (N/m) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="hand" position="0 0 0"/>
  <UniformMass vertexMass="0.01"/>
  <Trajectory name="traj" times="0 1" positions="0 0 0  0.1 0 0"/>
  <HandController trajectory="@traj"/>
</Node>
