<!-- expect: cell 0 refers to point 0 but the file has no points (POINTS 0) -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh/no_points.vtk"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
