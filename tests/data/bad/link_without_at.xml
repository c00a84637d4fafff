<!-- expect: a link is written '@path' -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass vertexMass="1" mstate="dofs"/>
</Node>
