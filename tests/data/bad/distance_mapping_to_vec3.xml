<!-- expect: (Vec3d); this mapping maps Vec3d,Vec1d or Rigid3d,Vec1d -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <EdgeSetTopologyContainer edges="0 1"/>
  <UniformMass vertexMass="1"/>
  <Node name="distances">
    <MechanicalObject position="0 0 0"/>
    <DistanceMapping/>
  </Node>
</Node>
