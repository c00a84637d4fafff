<!-- expect: cannot open the mesh file -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/nonexistent.msh"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
