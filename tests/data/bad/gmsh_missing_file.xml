<!-- expect: cannot find 'mesh/nonexistent.msh': no such file in -->
<!-- expect: (the data search path: beside the scene, $FLEXGRAPH_DATA_PATH, then share/ and examples/ of the scene's folder and its ancestors; docs/scene-format.md) -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/nonexistent.msh"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
