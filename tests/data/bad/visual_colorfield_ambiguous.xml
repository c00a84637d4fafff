<!-- expect: set colorFieldOn (vertices or elements) -->
<Node name="root">
  <MechanicalObject name="frames" template="Rigid3d" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1  1 1 0 0 0 0 1"/>
  <MeshTopology name="line" lines="0 1  1 2  2 0"/>
  <BeamTubeModel name="tube" radius="0.01" colorField="0 1 2"/>
</Node>
