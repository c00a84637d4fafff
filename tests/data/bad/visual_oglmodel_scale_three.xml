<!-- expect: must be one number (a uniform scale); SOFA reads only the first of several -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0" triangles="0 1 2" scale="1 2 3"/>
</Node>
