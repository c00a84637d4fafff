<!-- expect: unresolved link mstate="@nowhere": no component or node named 'nowhere' -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass vertexMass="1" mstate="@nowhere"/>
</Node>
