<!-- expect: input names 2 states; this mapping reads one (SubsetMultiMapping reads several) -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <Node name="a"><MechanicalObject position="0 0 0  1 0 0"/></Node>
  <Node name="b"><MechanicalObject position="2 0 0  3 0 0"/></Node>
  <Node name="copy">
    <MechanicalObject/>
    <IdentityMapping input="@../a @../b"/>
  </Node>
</Node>
