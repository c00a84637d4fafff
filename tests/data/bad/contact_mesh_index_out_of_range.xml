<!-- expect: triangle vertex index 3 is out of range (3 vertices) -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MeshObstacle name="mesh" position="0 0 0  1 0 0  0 1 0" triangles="0 1 3"/>
</Node>
