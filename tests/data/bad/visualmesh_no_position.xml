<!-- expect: position is not given: link the vertices, e.g. position="@state.position" -->
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <MeshTopology name="mesh" tetrahedra="0 1 2 3"/>
  <VisualMesh topology="@mesh"/>
</Node>
