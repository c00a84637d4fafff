<!-- expect: vertices differ from position -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" vertices="0 0 0  1 0 0  1 1 0  0 2 0"/>
</Node>
