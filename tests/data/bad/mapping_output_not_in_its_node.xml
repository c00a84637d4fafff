<!-- expect: must be in this mapping's node -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <Node name="a"><MechanicalObject name="copy"/></Node>
  <Node name="b"><IdentityMapping output="@../a/copy"/></Node>
</Node>
