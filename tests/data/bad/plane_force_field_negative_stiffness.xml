<!-- expect: bad value for 'stiffness' (double): must be > 0 -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0"/>
  <UniformMass vertexMass="1"/>
  <PlaneForceField stiffness="-5"/>
</Node>
