<!-- expect: times_not_increasing.json: /hands/0/times/2: times must increase: 1 follows 1 -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" filename="trajectory/times_not_increasing.json"/>
</Node>
