<!-- expect: must be in [0, 6] -->
<Node name="root">
  <SparseGridTopology name="grid" n="4 4 4" fileTopology="../meshes/closed_cube.obj" nbVirtualFinerLevels="7"/>
  <MechanicalObject name="dofs"/>
</Node>
