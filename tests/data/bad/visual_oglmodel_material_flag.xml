<!-- expect: material: Diffuse's use flag must be 0 or 1, not '2' -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" material="Default Diffuse 2 1 0 0 1 Ambient 1 0.2 0 0 1"/>
</Node>
