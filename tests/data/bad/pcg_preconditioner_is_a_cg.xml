<!-- expect: (CGLinearSolver), an iterative solver; a preconditioner must apply one fixed linear operator -->
<Node name="root">
  <EulerImplicitSolver/>
  <PCGLinearSolver preconditioner="@cg"/>
  <CGLinearSolver name="cg"/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
