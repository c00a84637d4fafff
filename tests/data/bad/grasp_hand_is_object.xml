<!-- expect: the hand and the grasped object are the same state /root/dofs -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <GraspConstraint name="grasp" indices="1" hand="@dofs"/>
</Node>
