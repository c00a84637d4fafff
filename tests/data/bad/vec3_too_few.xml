<!-- expect: expected 3 numbers (Vec3), got 2 -->
<Node name="root" gravity="0 -9.81">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
