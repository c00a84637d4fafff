<!-- expect: material: unknown entry 'Glossy' -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" material="Default Diffuse 1 1 0 0 1 Glossy 1 0.5"/>
</Node>
