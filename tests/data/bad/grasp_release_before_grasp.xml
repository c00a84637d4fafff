<!-- expect: releaseTime 0.5 s must be after graspTime 1 s -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Node name="hand">
    <MechanicalObject name="dofs" position="0 0 0"/>
    <FixedProjectiveConstraint indices="0"/>
  </Node>
  <Node name="object">
    <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
    <UniformMass vertexMass="1"/>
    <GraspConstraint name="grasp" indices="0" hand="@/hand/dofs" graspTime="1" releaseTime="0.5"/>
  </Node>
</Node>
