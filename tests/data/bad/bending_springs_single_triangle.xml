<!-- expect: /root/mesh has no edge shared by two triangles: no bending spring -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0" triangles="0 1 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangularBendingSprings name="bend" stiffness="300" damping="1"/>
</Node>
