<!-- expect: holds several hands (left, right); choose one with 'hand' -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" filename="trajectory/two_hands.json"/>
</Node>
