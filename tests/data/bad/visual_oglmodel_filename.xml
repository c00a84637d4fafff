<!-- expect: reads no mesh file itself -->
<!-- expect: MeshOBJLoader -->
<Node name="root">
  <OglModel name="visual" filename="mesh/liver.obj"/>
</Node>
