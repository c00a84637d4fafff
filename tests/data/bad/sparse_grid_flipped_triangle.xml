<!-- expect: the edge between points 1 (1 0 0) and 5 (1 0 1) is used 2 time(s) from the first to the second and 0 the other way (two triangles meet there with the same orientation -->
<!-- The unit cube with one triangle (1 6 5 written 1 5 6) turned inside out. -->
<Node name="root">
  <SparseGridTopology name="grid" n="3 3 3" position="0 0 0  1 0 0  1 1 0  0 1 0  0 0 1  1 0 1  1 1 1  0 1 1"
                      triangles="0 3 2  0 2 1  4 5 6  4 6 7  0 1 5  0 5 4  3 7 6  3 6 2  0 4 7  0 7 3  1 2 6  1 5 6"/>
  <MechanicalObject name="dofs"/>
</Node>
