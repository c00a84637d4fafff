<!-- expect: normal is the zero vector -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <PlaneForceField normal="0 0 0" stiffness="100"/>
</Node>
