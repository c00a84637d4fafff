<!-- expect: indexPairs holds 3 numbers: it needs pairs (input, point), at least one -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <Node name="a"><MechanicalObject position="0 0 0  1 0 0"/></Node>
  <Node name="b"><MechanicalObject position="2 0 0  3 0 0"/></Node>
  <Node name="joined">
    <MechanicalObject position="0 0 0  2 0 0"/>
    <SubsetMultiMapping input="@../a @../b" indexPairs="0 0 1"/>
  </Node>
</Node>
