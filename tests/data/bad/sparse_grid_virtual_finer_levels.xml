<!-- expect: nbVirtualFinerLevels = 2: SOFA's virtual finer grids -->
<Node name="root">
  <SparseGridTopology name="grid" n="4 4 4" fileTopology="../meshes/closed_cube.obj" nbVirtualFinerLevels="2"/>
  <MechanicalObject name="dofs"/>
</Node>
