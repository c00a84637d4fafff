<!-- expect: give either topology or position and triangles, not both -->
<Node name="root">
  <MeshTopology name="top" position="0 0 0  1 0 0  0 1 0" triangles="0 1 2"/>
  <MeshObstacle name="mesh" topology="@top" triangles="0 1 2"/>
</Node>
