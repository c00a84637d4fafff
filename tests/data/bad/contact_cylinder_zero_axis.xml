<!-- expect: bad value for 'axis' (Vec3): must be a non-zero vector -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" axis="0 0 0" radius="0.025" height="0.1"/>
</Node>
