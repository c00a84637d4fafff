<!-- expect: triangle 0 (nodes 0 1 2) is flat: its corners are collinear -->
<!-- fails-at: run -->
<Node name="root" gravity="0 0 0">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" triangles="0 1 2"/>
  <MechanicalObject name="dofs" rest_position="0 0 0  1 0 0  0 1 0" position="0 0 0  1 0 0  2 0 0"/>
  <TriangularFEMForceField name="fem" youngModulus="60" poissonRatio="0.3"/>
  <FixedProjectiveConstraint indices="0 1"/>
</Node>
