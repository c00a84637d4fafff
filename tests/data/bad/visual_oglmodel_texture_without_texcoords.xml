<!-- expect: texturename is given but there are no texcoords -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" texturename="texture/too_wide.png"/>
</Node>
