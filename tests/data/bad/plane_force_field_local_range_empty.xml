<!-- expect: is empty: its first index is after its last -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <PlaneForceField localRange="1 0"/>
</Node>
