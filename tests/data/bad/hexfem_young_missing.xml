<!-- expect: set youngModulus -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="4 2 2" min="0 0 0" max="3 1 1"/>
  <MechanicalObject name="dofs"/>
  <HexahedronFEMForceField name="fem" poissonRatio="0.3"/>
</Node>
