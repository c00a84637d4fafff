<!-- expect: index range '0-4-0' has a zero step -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  2 0 0  3 0 0  4 0 0"/>
  <FixedProjectiveConstraint indices="0-4-0"/>
</Node>
