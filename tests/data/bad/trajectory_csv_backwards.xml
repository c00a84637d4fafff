<!-- expect: trajectory/backwards.csv:4: times of hand 'left' must increase: 0.25 follows 0.5 -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" filename="trajectory/backwards.csv"/>
</Node>
