<!-- expect: 'preconditioner' names /root/inner (PCGLinearSolver), an iterative solver -->
<Node name="root">
  <EulerImplicitSolver linearSolver="@outer"/>
  <PCGLinearSolver name="outer" preconditioner="@inner"/>
  <PCGLinearSolver name="inner" preconditioner="@jacobi"/>
  <JacobiPreconditioner name="jacobi"/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
