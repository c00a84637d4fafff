<!-- expect: shapePath="analytic" but /root/table (BoxObstacle) has no analytic distance -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <BoxObstacle name="table" halfExtents="1 1 0.1"/>
  <MechanicalObject name="dofs" position="0 0 0.2"/>
  <UniformMass vertexMass="1"/>
  <ObstacleContactForceField obstacles="@table" contactRadius="1e-3" stiffness="1e4" shapePath="analytic"/>
</Node>
