<!-- expect: trajectory/short_row.csv:4: 4 columns, expected 5 (hand,time,x,y,z) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" filename="trajectory/short_row.csv"/>
</Node>
