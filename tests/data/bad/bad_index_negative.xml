<!-- expect: bad integer '-1' -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <FixedProjectiveConstraint indices="-1"/>
</Node>
