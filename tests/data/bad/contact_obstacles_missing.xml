<!-- expect: no obstacles: set obstacles="@/cylinder ..." -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0.06"/>
  <UniformMass vertexMass="1"/>
  <ObstacleContactForceField contactRadius="1.55e-3" stiffness="1e4"/>
</Node>
