<!-- expect: bad value for 'rayleighMass' (double): must be >= 0 -->
<Node name="root">
  <EulerImplicitSolver rayleighMass="-0.5"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
