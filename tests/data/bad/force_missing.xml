<!-- expect: no force given: set forces, force or totalForce -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass vertexMass="1"/>
  <ConstantForceField name="load" indices="0"/>
</Node>
