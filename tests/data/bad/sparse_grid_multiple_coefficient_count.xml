<!-- expect: /root/grid: SparseGridMultipleTopology: massCoefs has 1 values for 2 files in fileTopologies: give one per file -->
<Node name="root">
  <SparseGridMultipleTopology name="grid" n="3 3 3" finestConnectivity="false"
      fileTopologies="../meshes/closed_cube.obj ../meshes/closed_cube.obj" stiffnessCoefs="1 2" massCoefs="1"/>
  <MechanicalObject name="dofs"/>
</Node>
