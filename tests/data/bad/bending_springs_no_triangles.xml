<!-- expect: /root/mesh has no triangles -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangularBendingSprings name="bend" stiffness="300" damping="1"/>
</Node>
