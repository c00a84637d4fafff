<!-- expect: no cell kept: the surface meets no cell of the grid between min (2 2 2) and max (3 3 3) -->
<Node name="root">
  <SparseGridTopology name="grid" n="4 4 4" fileTopology="../meshes/closed_cube.obj" min="2 2 2" max="3 3 3"/>
  <MechanicalObject name="dofs"/>
</Node>
