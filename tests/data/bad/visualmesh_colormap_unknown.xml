<!-- expect: bad value for 'colorMap' -->
<!-- expect: colour '#12345Z' is not a colour name or '#rrggbb' -->
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <MeshTopology name="mesh" tetrahedra="0 1 2 3"/>
  <VisualMesh position="@dofs.position" topology="@mesh" colorMap="#277DA1 #12345Z"/>
</Node>
