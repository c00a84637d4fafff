<!-- expect: cell 4 refers to point 5 but the file has 5 points (0 to 4) -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh/index.vtk"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
