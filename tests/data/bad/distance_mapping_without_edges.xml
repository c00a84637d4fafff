<!-- expect: has no edges to measure -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <EdgeSetTopologyContainer name="edges"/>
  <UniformMass vertexMass="1"/>
  <Node name="distances">
    <MechanicalObject template="Vec1"/>
    <DistanceMapping topology="@../edges"/>
  </Node>
</Node>
