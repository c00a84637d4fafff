<!-- expect: crossSectionRadius 0.03 m must be below radius 0.02605 m -->
<Node name="root">
  <TorusMeshGenerator name="torus" radius="0.02605" crossSectionRadius="0.03"/>
  <MeshTopology name="mesh" position="@torus.position" tetrahedra="@torus.tetrahedra"/>
</Node>
