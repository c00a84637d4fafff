<!-- expect: HexahedralFEMForceFieldAndMass has no method small -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="4 2 2" min="0 0 0" max="3 1 1"/>
  <MechanicalObject name="dofs"/>
  <HexahedralFEMForceFieldAndMass name="fem" method="small" youngModulus="1e5" poissonRatio="0.3" density="1000"/>
</Node>
