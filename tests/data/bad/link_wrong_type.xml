<!-- expect: link 'mstate=@linear' names an object that is not a MechanicalState -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver name="linear"/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass vertexMass="1" mstate="@linear"/>
</Node>
