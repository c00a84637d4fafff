<!-- expect: nodes but /root/dofs has 2 points -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <RegularGridTopology n="2 2 2" min="0 0 0" max="1 1 1"/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <RegularGridSpringForceField stiffness="10"/>
</Node>
