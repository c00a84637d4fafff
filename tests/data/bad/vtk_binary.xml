<!-- expect: binary.vtk: byte 251: expected CELLS -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh/binary.vtk"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
