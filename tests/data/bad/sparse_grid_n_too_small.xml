<!-- expect: every axis needs at least 2 nodes (y has 1); SOFA would silently use 2 -->
<Node name="root">
  <SparseGridTopology name="grid" n="4 1 4" fileTopology="../meshes/closed_cube.obj"/>
  <MechanicalObject name="dofs"/>
</Node>
