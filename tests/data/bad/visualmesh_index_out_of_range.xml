<!-- expect: the volume elements of '/root/mesh' use vertex 4 but position has 4 vertices -->
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <MeshTopology name="mesh" tetrahedra="0 1 2 4"/>
  <VisualMesh position="@dofs.position" topology="@mesh"/>
</Node>
