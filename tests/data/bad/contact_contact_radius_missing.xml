<!-- expect: set contactRadius (m) and stiffness (N/m) -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <BoxObstacle name="table" halfExtents="1 1 0.1"/>
  <MechanicalObject name="dofs" position="0 0 0.2"/>
  <UniformMass vertexMass="1"/>
  <ObstacleContactForceField obstacles="@table" stiffness="1e4"/>
</Node>
