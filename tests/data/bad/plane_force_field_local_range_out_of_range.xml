<!-- expect: localRange bound 4 must be -1 (no bound) or a point index -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <PlaneForceField localRange="0 4"/>
</Node>
