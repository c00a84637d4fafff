<!-- expect: no such file -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <include href="include/does_not_exist.xml"/>
</Node>
