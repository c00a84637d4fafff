<!-- expect: /root/mesh has no quads -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  1 1 0" triangles="0 1 2  1 3 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <QuadBendingSprings name="bend"/>
</Node>
