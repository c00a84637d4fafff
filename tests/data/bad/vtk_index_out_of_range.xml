<!-- expect: '5' is not an integer in [0, 4] -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh/index.vtk"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
