<!-- expect: '..' goes above the root node -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Node name="body">
    <MechanicalObject name="dofs" position="0 0 0"/>
    <UniformMass vertexMass="1" mstate="@../../.."/>
  </Node>
</Node>
