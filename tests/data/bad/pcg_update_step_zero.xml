<!-- expect: update_step -->
<!-- expect: must be > 0 -->
<Node name="root">
  <EulerImplicitSolver/>
  <PCGLinearSolver preconditioner="@ldl" update_step="0"/>
  <SparseLDLSolver name="ldl"/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
