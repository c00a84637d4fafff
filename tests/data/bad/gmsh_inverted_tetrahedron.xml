<!-- expect: is inverted: volume -0.1666 -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/inverted.msh"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
