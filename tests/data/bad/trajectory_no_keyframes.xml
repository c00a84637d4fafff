<!-- expect: no keyframes: set times and positions, or filename -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Trajectory name="traj" template="Vec3d" times="0 1"/>
</Node>
