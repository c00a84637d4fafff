<!-- expect: bad value for 'damping' (double): must be >= 0 -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0"/>
  <UniformMass vertexMass="1"/>
  <PlaneForceField damping="-1"/>
</Node>
