<!-- expect: bad value for 'symplectic' -->
<Node name="root">
  <EulerExplicitSolver symplectic="maybe"/>
  <MechanicalObject position="0 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
