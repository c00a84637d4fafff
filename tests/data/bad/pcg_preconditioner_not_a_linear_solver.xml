<!-- expect: link 'preconditioner=@dofs' names an object that is not a LinearSolver -->
<Node name="root">
  <EulerImplicitSolver/>
  <PCGLinearSolver preconditioner="@dofs"/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
