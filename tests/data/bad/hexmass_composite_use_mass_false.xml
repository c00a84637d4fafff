<!-- expect: /root/fem: HexahedronCompositeFEMForceFieldAndMass: useMass="false" needs totalMass (kg) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <SparseGridTopology name="grid" n="3 3 3" fileTopology="../meshes/closed_cube.obj" nbVirtualFinerLevels="1"/>
  <MechanicalObject name="dofs"/>
  <HexahedronCompositeFEMForceFieldAndMass name="fem" nbVirtualFinerLevels="1" useMass="false" youngModulus="1e5" poissonRatio="0.3" density="1000"/>
</Node>
