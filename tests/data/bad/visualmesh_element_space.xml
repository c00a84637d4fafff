<!-- expect: bad value for 'elementSpace' (double): must be in [0, 1] -->
<!-- Past 1 the elements would be turned inside out through their centres. -->
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <MeshTopology name="mesh" tetrahedra="0 1 2 3"/>
  <VisualMesh position="@dofs.position" topology="@mesh" elementSpace="1.5"/>
</Node>
