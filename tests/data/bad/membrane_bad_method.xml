<!-- expect: 'polar' is not one of: large small -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0" triangles="0 1 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangularFEMForceField name="fem" method="polar" youngModulus="60" poissonRatio="0.3"/>
</Node>
