<!-- expect: cell 1 lists no points (its point count is 0) -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh/empty_cell.vtk"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
