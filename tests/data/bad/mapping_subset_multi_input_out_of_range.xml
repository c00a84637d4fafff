<!-- expect: input of indexPairs 2 is out of range: the input list has 2 states -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <Node name="a"><MechanicalObject position="0 0 0  1 0 0"/></Node>
  <Node name="b"><MechanicalObject position="2 0 0  3 0 0"/></Node>
  <Node name="joined">
    <MechanicalObject/>
    <SubsetMultiMapping input="@../a @../b" indexPairs="0 0  2 1"/>
  </Node>
</Node>
