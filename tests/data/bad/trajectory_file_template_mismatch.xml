<!-- expect: hand 'right' is Rigid3d but this Trajectory is Vec3d; set template="Rigid3d" -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" filename="trajectory/two_hands.json" hand="right"/>
</Node>
