<!-- expect: both update_step and /root/rate.assemblingRate set the preconditioner's refresh rate -->
<Node name="root">
  <EulerImplicitSolver/>
  <PreconditionedMatrixFreeSystem name="rate" assemblingRate="2"/>
  <PCGLinearSolver preconditioner="@ldl" update_step="3"/>
  <SparseLDLSolver name="ldl"/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
