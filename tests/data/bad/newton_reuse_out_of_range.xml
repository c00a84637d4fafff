<!-- expect: bad value for 'reuseFactorization' (double): must be in [0, 0.5] -->
<!-- A chord step is kept only while the decrement shrinks by rho; rho >= 1 would
     keep a factor that no longer converges, so rho is limited to 0.5. -->
<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver/>
  <NewtonRaphsonSolver name="newton" reuseFactorization="0.9"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <FixedProjectiveConstraint indices="0"/>
</Node>
