<!-- expect: has 3 points but no triangles or quads: SparseGridTopology voxelises a closed surface, not a point cloud -->
<Node name="root">
  <SparseGridTopology name="grid" n="4 4 4" position="0 0 0  1 0 0  0 1 1"/>
  <MechanicalObject name="dofs"/>
</Node>
