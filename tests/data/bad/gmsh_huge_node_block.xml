<!-- expect: huge_node_block.msh:7: unexpected end of file in $Nodes -->
<!-- A 4.1 node block that announces 2e9 nodes and holds one: read as it comes, not allocated from the header. -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/huge_node_block.msh"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
