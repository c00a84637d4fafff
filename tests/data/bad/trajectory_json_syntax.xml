<!-- expect: trajectory/syntax_error.json:5:69: invalid JSON -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" filename="trajectory/syntax_error.json"/>
</Node>
