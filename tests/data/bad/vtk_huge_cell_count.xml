<!-- expect: huge_cell_count.vtk:8: unexpected end of file: expected the point count of cell 1 -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh/huge_cell_count.vtk"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
