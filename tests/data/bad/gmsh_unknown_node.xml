<!-- expect: element refers to node 60, which $Nodes does not define -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/unknown_node.msh"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
