<!-- expect: are flat at rest (a corner on the edge's line) -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0.5 0 0" triangles="0 1 2  1 0 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <FastTriangularBendingSprings name="bend" bendingStiffness="100"/>
</Node>
