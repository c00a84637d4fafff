<!-- expect: /root/tetra/Container sets 'tetrahedra', but as the mapping's output its elements come from the mapping -->
<Node name="root">
  <RegularGridTopology name="grid" n="2 2 2"/>
  <Node name="tetra">
    <MeshTopology name="Container" tetrahedra="0 1 2 3"/>
    <Hexa2TetraTopologicalMapping input="@../grid" output="@Container"/>
  </Node>
</Node>
