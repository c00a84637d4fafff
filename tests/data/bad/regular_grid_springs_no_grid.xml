<!-- expect: no RegularGridTopology found -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <RegularGridSpringForceField stiffness="10"/>
</Node>
