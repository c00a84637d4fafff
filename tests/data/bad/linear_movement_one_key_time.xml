<!-- expect: keyTimes has 1 time(s): a movement needs at least two key times -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <LinearMovementProjectiveConstraint indices="0" keyTimes="0" movements="0 0 0"/>
</Node>
