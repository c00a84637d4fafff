<!-- expect: HexahedralFEMForceField has no method small -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="4 2 2" min="0 0 0" max="3 1 1"/>
  <MechanicalObject name="dofs"/>
  <HexahedralFEMForceField name="fem" method="small" youngModulus="1e5" poissonRatio="0.3"/>
</Node>
