<!-- expect: firstOrder is not supported by flexgraph's EulerImplicitSolver -->
<Node name="root">
  <EulerImplicitSolver name="solver" firstOrder="1"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
