<!-- expect: omega -->
<!-- expect: must be in (0, 2) -->
<Node name="root">
  <EulerImplicitSolver/>
  <PCGLinearSolver preconditioner="@ssor"/>
  <SSORPreconditioner name="ssor" omega="2"/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
