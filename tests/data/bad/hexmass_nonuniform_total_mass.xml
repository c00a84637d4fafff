<!-- expect: totalMass is the mass with useMass="false" only -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <SparseGridTopology name="grid" n="3 3 3" fileTopology="../meshes/closed_cube.obj" nbVirtualFinerLevels="1"/>
  <MechanicalObject name="dofs"/>
  <NonUniformHexahedronFEMForceFieldAndMass name="fem" nbVirtualFinerLevels="1" totalMass="3" youngModulus="1e5" poissonRatio="0.3" density="1000"/>
</Node>
