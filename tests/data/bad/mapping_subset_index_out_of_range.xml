<!-- expect: selected point 5 is out of range: /root/dofs has 2 points -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <Node name="copy">
    <MechanicalObject/>
    <SubsetMapping indices="1 5"/>
  </Node>
</Node>
