<!-- expect: 'jet' is not one of: viridis gray -->
<Node name="root">
  <MechanicalObject name="points" position="0 0 0  1 0 0  0 1 0"/>
  <MeshTopology name="surface" triangles="0 1 2"/>
  <OglModel name="visual" colorField="0 1 2" colorMap="jet"/>
</Node>
