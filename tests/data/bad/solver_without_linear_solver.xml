<!-- expect: no linear solver found in node /root -->
<Node name="root">
  <EulerImplicitSolver name="solver"/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
