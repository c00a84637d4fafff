<!-- expect: /root/fem: HexahedronCompositeFEMForceFieldAndMass: nbVirtualFinerLevels = 3, but /root/grid voxelises 2 finer levels -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <SparseGridMultipleTopology name="grid" n="3 3 3" finestConnectivity="false" nbVirtualFinerLevels="2"
      fileTopologies="../meshes/closed_cube.obj" stiffnessCoefs="1" massCoefs="1"/>
  <MechanicalObject name="dofs"/>
  <HexahedronCompositeFEMForceFieldAndMass name="fem" nbVirtualFinerLevels="3" youngModulus="1e5" poissonRatio="0.3" density="1000"/>
</Node>
