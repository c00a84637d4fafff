<!-- expect: times must increase: keyframe 2 at t = 1 s follows t = 1 s -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" times="0 1 1" positions="0 0 0  1 0 0  2 0 0"/>
</Node>
