<!-- expect: (JacobiPreconditioner) only approximates A^-1: name it in a PCGLinearSolver's 'preconditioner' -->
<Node name="root">
  <EulerImplicitSolver/>
  <JacobiPreconditioner/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
