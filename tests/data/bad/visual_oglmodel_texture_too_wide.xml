<!-- expect: too_wide.png: the image is 8193 x 2 px; a texture may have at most 8192 px on a side -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" texcoords="0 0  1 0  1 1  0 1" texturename="texture/too_wide.png"/>
</Node>
