<!-- expect: cyclic include of 'cycle_a.inc.xml' -->
<!-- expect-in: include/cycle_b.inc.xml -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <include href="include/cycle_a.inc.xml"/>
</Node>
