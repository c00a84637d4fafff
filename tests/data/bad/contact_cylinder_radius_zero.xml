<!-- expect: bad value for 'radius' (double): must be > 0 -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0" height="0.1"/>
</Node>
