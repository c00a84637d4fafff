<!-- expect: blank_node_count.msh:5: expected a value in $Nodes, not a blank line -->
<!-- Found by fuzz_mesh_gmsh: a blank line where a count or a node tag belongs was read as its first field (out of bounds). -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/blank_node_count.msh"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
