<!-- expect: no springs: every family has zero stiffness and damping -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <RegularGridTopology n="2 2 2" min="0 0 0" max="1 1 1"/>
  <MechanicalObject/>
  <UniformMass vertexMass="1"/>
  <RegularGridSpringForceField stiffness="0" damping="0"/>
</Node>
