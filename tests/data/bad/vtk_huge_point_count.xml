<!-- expect: huge_point_count.vtk:6: unexpected end of file: expected a number -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh/huge_point_count.vtk"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
