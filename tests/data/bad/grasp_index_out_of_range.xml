<!-- expect: index 5 is out of range: /root/object/dofs has 2 points -->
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
    <GraspConstraint name="grasp" indices="0 5" hand="@/hand/dofs"/>
  </Node>
</Node>
