<!-- expect: bad value for 'linesStiffness' (double): must be >= 0 -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <RegularGridTopology n="2 2 2" min="0 0 0" max="1 1 1"/>
  <MechanicalObject/>
  <UniformMass vertexMass="1"/>
  <RegularGridSpringForceField linesStiffness="-10"/>
</Node>
