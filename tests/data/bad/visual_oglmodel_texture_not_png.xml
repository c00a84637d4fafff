<!-- expect: visual_oglmodel_texture_not_png.xml: neither a PNG nor a BMP file -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" texcoords="0 0  1 0  1 1  0 1" texturename="visual_oglmodel_texture_not_png.xml"/>
</Node>
