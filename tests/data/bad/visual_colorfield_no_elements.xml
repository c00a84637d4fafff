<!-- expect: colorFieldOn is elements but the topology has no tetrahedra -->
<Node name="root">
  <MechanicalObject name="points" position="0 0 0  1 0 0  0 1 0"/>
  <MeshTopology name="surface" triangles="0 1 2"/>
  <OglModel name="visual" colorField="" colorFieldOn="elements"/>
</Node>
