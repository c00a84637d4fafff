<!-- expect: repeats tetrahedron 0 -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/duplicate.msh"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
