<!-- expect: only ASCII legacy VTK files are supported, this one is 'BINARY' -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh/binary.vtk"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
