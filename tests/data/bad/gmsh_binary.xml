<!-- expect: binary .msh files are not supported -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/binary.msh"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
