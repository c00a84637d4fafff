<!-- expect: material and colorField both colour the surface -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" colorField="0 1 2 3" material="Default Diffuse 1 1 0 0 1"/>
</Node>
