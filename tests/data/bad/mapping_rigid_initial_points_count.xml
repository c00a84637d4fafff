<!-- expect: initialPoints has 4 numbers, not 3 per output point -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1"/>
  <UniformMass vertexMass="1"/>
  <Node name="points">
    <MechanicalObject/>
    <RigidMapping initialPoints="1 0 0 2"/>
  </Node>
</Node>
