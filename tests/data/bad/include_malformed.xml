<!-- expect: malformed XML: not well-formed -->
<!-- expect-in: include/malformed.inc.xml -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <include href="include/malformed.inc.xml"/>
</Node>
