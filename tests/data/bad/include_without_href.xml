<!-- expect: <include> needs an href attribute -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <include file="parts.xml"/>
</Node>
