<!-- expect: vertexValues (@values.position) has 3 values for 4 vertices: give one per vertex -->
<!-- SOFA draws a short list uncoloured without a word; flexgraph says so. -->
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <MechanicalObject name="values" template="Vec1d" position="0 1 2"/>
  <MeshTopology name="mesh" tetrahedra="0 1 2 3"/>
  <VisualMesh position="@dofs.position" topology="@mesh" vertexValues="@values.position"/>
</Node>
