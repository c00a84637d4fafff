<!-- expect: dmin 1 is above dmax -1 -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <FixedPlaneProjectiveConstraint direction="0 0 1" dmin="1" dmax="-1"/>
</Node>
