<!-- expect: cannot find 'trajectory/does_not_exist.json': no such file in -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" filename="trajectory/does_not_exist.json"/>
</Node>
