<!-- expect: cell type 24 is not supported -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh/quadratic.vtk"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
