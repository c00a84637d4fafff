<!-- expect: /root/mesh has no quads -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0" triangles="0 1 2  0 2 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <QuadularBendingSprings name="bend" stiffness="3000" damping="1"/>
</Node>
