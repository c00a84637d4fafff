<!-- expect: bad value for 'height' (double): must be > 0 -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0.025" height="-0.1"/>
</Node>
