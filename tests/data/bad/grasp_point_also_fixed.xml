<!-- expect: /root/object/anchor: conflicting constraints on the same point -->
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
    <GraspConstraint name="grasp" indices="1" hand="@/hand/dofs"/>
    <FixedProjectiveConstraint name="anchor" indices="1"/>
  </Node>
</Node>
