<!-- expect: acts on /root/hand/dofs, which another ODE solver (or none) animates -->
<Node name="root">
  <Node name="hand">
    <MechanicalObject name="dofs" position="0 0 0"/>
  </Node>
  <Node name="object">
    <EulerImplicitSolver/>
    <SparseLDLSolver/>
    <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
    <UniformMass vertexMass="1"/>
    <GraspConstraint name="grasp" indices="0" hand="@/hand/dofs"/>
  </Node>
</Node>
