<!-- expect: bad value for 'halfExtents' (Vec3): every half extent must be > 0 -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <BoxObstacle name="table" halfExtents="1 0 0.1"/>
</Node>
