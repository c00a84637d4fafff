<!-- expect: no triangles or quads to draw in src="@volume" (a volume mesh? its surface needs a Tetra2TriangleTopologicalMapping) -->
<Node name="root">
  <MeshGmshLoader name="volume" filename="../render/one_tet.msh" createSubelements="false"/>
  <OglModel name="visual" src="@volume"/>
</Node>
