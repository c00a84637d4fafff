<!-- expect: cannot open the mesh file (a folder) -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
