<!-- expect: 'scale' (uniform) and 'scale3d' or 'sx sy sz' are both written -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" scale="2" scale3d="1 1 2"/>
</Node>
