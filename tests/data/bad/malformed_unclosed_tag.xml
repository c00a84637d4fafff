<!-- expect: malformed XML: not well-formed -->
<!-- The inner <Node> is never closed. -->
<Node name="root">
  <DefaultAnimationLoop/>
  <Node name="chain">
    <EulerImplicitSolver/>
    <SparseLDLSolver/>
    <MechanicalObject position="0 0 0"/>
</Node>
