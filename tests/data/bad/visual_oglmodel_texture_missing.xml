<!-- expect: texturename: -->
<!-- expect: cannot find 'no_such_texture.png' -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" texcoords="0 0  1 0  1 1  0 1" texturename="no_such_texture.png"/>
</Node>
