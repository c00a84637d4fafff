<!-- expect: expected a multiple of 2 numbers (list of Vec2), got 5 -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" template="Vec2d" position="0 0  1 0  1"/>
</Node>
