<!-- expect: keyTimes must increase strictly: keyTimes[2] = 1 s follows 2 s -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <LinearMovementProjectiveConstraint indices="0" keyTimes="0 2 1" movements="0 0 0  1 0 0  2 0 0"/>
</Node>
