<!-- expect: bad value for 'maxSubSteps' (unsigned): must be in [1, 1048576] -->
<!-- 2^32 - 1 pieces: beyond the documented bound (the halving test overflowed at 2^31 and recursed without end). -->
<Node name="root">
  <EulerImplicitSolver maxSubSteps="4294967295"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
