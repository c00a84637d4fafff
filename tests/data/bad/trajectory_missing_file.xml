<!-- expect: does_not_exist.json: cannot open the trajectory file (no such file) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" filename="trajectory/does_not_exist.json"/>
</Node>
