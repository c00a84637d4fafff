<!-- expect: bad value for 'maxSubSteps' (unsigned): must be in [1, 1048576] -->
<Node name="root">
  <EulerImplicitSolver maxSubSteps="1048577"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
