<!-- expect: bad value for 'dt' (double): must be >= 1e-12, not 1e-320 -->
<!-- A denormal time step: positive, yet 1 / dt^2 overflows. -->
<Node name="root" dt="1e-320">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
