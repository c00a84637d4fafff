<!-- expect: must be a list of two or more colours -->
<!-- One colour is no map: there is nothing to spread the values over. -->
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <MeshTopology name="mesh" tetrahedra="0 1 2 3"/>
  <VisualMesh position="@dofs.position" topology="@mesh" colorMap="#277DA1"/>
</Node>
