<!-- expect: index 2 is out of range -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <FixedPlaneProjectiveConstraint direction="0 0 1" indices="0 2"/>
</Node>
