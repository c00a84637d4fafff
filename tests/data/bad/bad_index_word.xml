<!-- expect: bad integer 'two' -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  2 0 0"/>
  <FixedProjectiveConstraint indices="0 two"/>
</Node>
