<!-- expect: v1_count.msh:10: element of type 4 lists 3 nodes; this type has 4 -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/v1_count.msh"/>
</Node>
