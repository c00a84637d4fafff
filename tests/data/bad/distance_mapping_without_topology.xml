<!-- expect: no topology in this node's context to take the edges from -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <Node name="distances">
    <MechanicalObject template="Vec1"/>
    <DistanceMapping/>
  </Node>
</Node>
