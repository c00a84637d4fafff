<!-- expect: size=3 but 2 positions are given -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" size="3" position="0 0 0  1 0 0"/>
</Node>
