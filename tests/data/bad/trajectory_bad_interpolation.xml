<!-- expect: is not one of: linear cubic minimumJerk -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" times="0 1" positions="0 0 0  1 0 0" interpolation="spline"/>
</Node>
