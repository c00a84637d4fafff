<!-- expect: no hand: set hand= -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <GraspConstraint name="grasp" indices="0"/>
</Node>
