<!-- expect: bad integer '99999999999' -->
<Node name="root">
  <EulerImplicitSolver maxSubSteps="99999999999"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
