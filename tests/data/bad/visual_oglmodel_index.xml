<!-- expect: quad 0's vertex 7 is out of range: /root/visual has 4 vertices -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 7"/>
</Node>
