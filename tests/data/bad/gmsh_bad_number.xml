<!-- expect: 'zero' is not a number -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/bad_number.msh"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
