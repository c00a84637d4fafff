<!-- expect: bad value for 'dt' (double): must be >= 1e-12, not -0.01 -->
<Node name="root" dt="-0.01">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
