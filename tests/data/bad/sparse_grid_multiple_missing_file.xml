<!-- expect: /root/grid: SparseGridMultipleTopology: -->
<!-- expect: no_such_region.obj -->
<Node name="root">
  <SparseGridMultipleTopology name="grid" n="3 3 3" finestConnectivity="false"
      fileTopologies="../meshes/closed_cube.obj no_such_region.obj" stiffnessCoefs="1 2" massCoefs="1 1"/>
  <MechanicalObject name="dofs"/>
</Node>
