<!-- expect: has no triangles, quads or tetrahedra to draw -->
<Node name="root">
  <MechanicalObject name="points" position="0 0 0  1 0 0"/>
  <MeshTopology name="line" lines="0 1"/>
  <OglModel name="visual"/>
</Node>
