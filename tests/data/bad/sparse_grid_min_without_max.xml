<!-- expect: give min and max together -->
<Node name="root">
  <SparseGridTopology name="grid" n="4 4 4" fileTopology="../meshes/closed_cube.obj" min="-1 -1 -1"/>
  <MechanicalObject name="dofs"/>
</Node>
