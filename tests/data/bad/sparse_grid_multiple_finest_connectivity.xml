<!-- expect: /root/grid: SparseGridMultipleTopology: finestConnectivity="true" (SOFA's default here) is not supported -->
<Node name="root">
  <SparseGridMultipleTopology name="grid" n="3 3 3" fileTopologies="../meshes/closed_cube.obj" stiffnessCoefs="1"
      massCoefs="1"/>
  <MechanicalObject name="dofs"/>
</Node>
