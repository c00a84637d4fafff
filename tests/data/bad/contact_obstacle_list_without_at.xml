<!-- expect: a link list is written '@path1 @path2 ...', got 'cylinder' -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <BoxObstacle name="table" halfExtents="1 1 0.1"/>
  <MechanicalObject name="dofs" position="0 0 0.2"/>
  <UniformMass vertexMass="1"/>
  <ObstacleContactForceField obstacles="@table cylinder" contactRadius="1e-3" stiffness="1e4"/>
</Node>
