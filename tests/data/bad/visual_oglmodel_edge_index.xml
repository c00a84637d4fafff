<!-- expect: edge 1's vertex 3 is out of range: /root/visual has 3 vertices -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0" edges="0 1  1 3"/>
</Node>
