<!-- expect: element type 11 is not supported -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/tet10.msh"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
