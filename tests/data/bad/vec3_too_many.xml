<!-- expect: expected 3 numbers (Vec3), got 4 -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0" translation="1 2 3 4"/>
</Node>
