<!-- expect: this OglModel has none (it draws the state in context) -->
<Node name="root">
  <MechanicalObject name="points" position="0 0 0  1 0 0  0 1 0"/>
  <MeshTopology name="surface" triangles="0 1 2"/>
  <OglModel name="visual" translation="0 0 1"/>
</Node>
