<!-- expect: material: missing Specular alpha -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" material="Default Specular 1 1 0 0"/>
</Node>
