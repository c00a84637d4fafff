<!-- expect: index.obj:5: position index 4 is out of range -->
<Node name="root">
  <MeshOBJLoader name="loader" filename="mesh/index.obj"/>
</Node>
