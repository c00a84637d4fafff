<!-- expect: 'translation' and its old spelling 'dx dy dz' are both written -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" translation="1 0 0" dx="1"/>
</Node>
