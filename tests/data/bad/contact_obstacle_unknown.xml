<!-- expect: unresolved link obstacles="@/table": node /root has no child or component named 'table' -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0.025" height="0.1"/>
  <MechanicalObject name="dofs" position="0 0 0.06"/>
  <UniformMass vertexMass="1"/>
  <ObstacleContactForceField obstacles="@cylinder @/table" contactRadius="1.55e-3" stiffness="1e4"/>
</Node>
