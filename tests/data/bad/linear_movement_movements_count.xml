<!-- expect: movements has 2 entries for 3 key times -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <LinearMovementProjectiveConstraint indices="0" keyTimes="0 1 2" movements="0 0 0  1 0 0"/>
</Node>
