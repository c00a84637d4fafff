<!-- expect: the points are (nearly) coplanar: their hull has no volume -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <ConvexHullObstacle name="hull" points="0 0 0  1 0 0  0 1 0  1 1 0"/>
</Node>
