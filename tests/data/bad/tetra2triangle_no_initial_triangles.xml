<!-- expect: noInitialTriangles=true would leave the output empty: flexgraph topologies do not change during a run -->
<Node name="root">
  <MechanicalObject position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <TetrahedronSetTopologyContainer name="tetras" tetrahedra="0 1 2 3"/>
  <Node name="surface">
    <TriangleSetTopologyContainer name="Container"/>
    <Tetra2TriangleTopologicalMapping input="@../tetras" output="@Container" noInitialTriangles="1"/>
  </Node>
</Node>
