<!-- expect: expected a multiple of 3 numbers (list of Vec3), got 5 -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0"/>
</Node>
