<!-- expect: must be two numbers 'min max' (or empty: the field's range), not 1 -->
<Node name="root">
  <MechanicalObject name="points" position="0 0 0  1 0 0  0 1 0"/>
  <MeshTopology name="surface" triangles="0 1 2"/>
  <OglModel name="visual" colorField="0 1 2" colorRange="5"/>
</Node>
