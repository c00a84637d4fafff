<!-- expect: 3 times but 2 positions; give one position per time -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" times="0 1 2" positions="0 0 0  1 0 0"/>
</Node>
