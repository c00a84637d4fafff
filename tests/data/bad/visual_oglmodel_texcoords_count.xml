<!-- expect: texcoords has 3 entries for 4 vertices -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" texcoords="0 0  1 0  1 1"/>
</Node>
