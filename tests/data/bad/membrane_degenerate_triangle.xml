<!-- expect: triangle 1 (nodes 0 1 3) is degenerate in the rest shape -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  2 0 0" triangles="0 1 2  0 1 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangularFEMForceField name="fem" youngModulus="60" poissonRatio="0.3"/>
</Node>
