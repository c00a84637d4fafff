<!-- expect: index 5 is out of range -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <LinearMovementProjectiveConstraint indices="5" keyTimes="0 1" movements="0 0 0  1 0 0"/>
</Node>
