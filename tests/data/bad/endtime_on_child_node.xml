<!-- expect: endTime is the length of the whole run: set it on the root node only -->
<Node name="root" dt="0.01">
  <Node name="body" endTime="1">
    <EulerImplicitSolver/>
    <SparseLDLSolver/>
    <MechanicalObject name="dofs" position="0 0 0"/>
    <UniformMass vertexMass="1"/>
  </Node>
</Node>
