<!-- expect: bad value for 'movements' -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <LinearMovementProjectiveConstraint indices="0" keyTimes="0 1" movements="0 0 0  1 0"/>
</Node>
