<!-- expect: 'preconditioner' names this solver itself -->
<Node name="root">
  <EulerImplicitSolver/>
  <PCGLinearSolver name="pcg" preconditioner="@pcg"/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
