<!-- expect: node /root has more than one linear solver (pcg, direct); choose one with a link -->
<Node name="root">
  <EulerImplicitSolver/>
  <PCGLinearSolver name="pcg" preconditioner="@jacobi"/>
  <JacobiPreconditioner name="jacobi"/>
  <SparseLDLSolver name="direct"/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
