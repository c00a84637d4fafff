<!-- expect: names an object (mass) that is not of type Obstacle -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0.06"/>
  <UniformMass name="mass" vertexMass="1"/>
  <ObstacleContactForceField obstacles="@mass" contactRadius="1.55e-3" stiffness="1e4"/>
</Node>
