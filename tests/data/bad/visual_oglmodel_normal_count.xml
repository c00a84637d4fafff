<!-- expect: normal has 2 entries for 3 vertices -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0" triangles="0 1 2" normal="0 0 1  0 0 1"/>
</Node>
