<!-- expect: bad number 'inf' -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <ConstantForceField force="0 inf 0"/>
</Node>
