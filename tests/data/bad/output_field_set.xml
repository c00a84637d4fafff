<!-- expect: 'indices' is an output of BoxROI and cannot be set -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <BoxROI name="box" box="-1 -1 -1  0.5 1 1" indices="0 1"/>
</Node>
