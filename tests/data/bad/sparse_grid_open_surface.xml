<!-- expect: is not a closed surface: the edge between points 0 (0 0 0) and 2 (1 1 0) is used 1 time(s) from the first to the second and 0 the other way (a border: the surface is open) -->
<!-- The unit cube with its first triangle (0 3 2) left out: a hole. -->
<Node name="root">
  <SparseGridTopology name="grid" n="3 3 3" position="0 0 0  1 0 0  1 1 0  0 1 0  0 0 1  1 0 1  1 1 1  0 1 1"
                      triangles="0 2 1  4 5 6  4 6 7  0 1 5  0 5 4  3 7 6  3 6 2  0 4 7  0 7 3  1 2 6  1 6 5"/>
  <MechanicalObject name="dofs"/>
</Node>
