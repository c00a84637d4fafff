<!-- expect: restLengths has 1 values for 2 edges; give one per edge -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  1 1 0"/>
  <EdgeSetTopologyContainer edges="0 1  1 2"/>
  <UniformMass vertexMass="1"/>
  <Node name="distances">
    <MechanicalObject template="Vec1"/>
    <DistanceMapping restLengths="1"/>
  </Node>
</Node>
