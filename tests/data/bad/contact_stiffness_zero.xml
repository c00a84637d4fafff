<!-- expect: bad value for 'stiffness' (double): must be > 0 -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0.025" height="0.1"/>
  <MechanicalObject name="dofs" position="0 0 0.06"/>
  <UniformMass vertexMass="1"/>
  <ObstacleContactForceField obstacles="@cylinder" contactRadius="1.55e-3" stiffness="0"/>
</Node>
