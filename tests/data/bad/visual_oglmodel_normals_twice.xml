<!-- expect: 'normals' (SOFA's old flag) and 'useNormals' are both written -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0" triangles="0 1 2" normals="1" useNormals="false"/>
</Node>
