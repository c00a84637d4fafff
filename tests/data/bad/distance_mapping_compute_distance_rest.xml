<!-- expect: computeDistance without applyRestPosition="true": SOFA leaves the output's rest distances at 0 -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <EdgeSetTopologyContainer edges="0 1"/>
  <UniformMass vertexMass="1"/>
  <Node name="distances">
    <MechanicalObject template="Vec1"/>
    <DistanceMapping computeDistance="true"/>
    <RestShapeSpringsForceField template="Vec1" stiffness="100"/>
  </Node>
</Node>
