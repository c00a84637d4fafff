<!-- expect: no_such_surface.obj -->
<Node name="root">
  <SparseGridTopology name="grid" n="4 4 4" filename="no_such_surface.obj"/>
  <MechanicalObject name="dofs"/>
</Node>
