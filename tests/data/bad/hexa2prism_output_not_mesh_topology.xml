<!-- expect: which cannot hold prisms; use a MeshTopology -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="2 2 2"/>
  <MechanicalObject/>
  <Node name="prisms">
    <TetrahedronSetTopologyContainer name="out"/>
    <Hexa2PrismTopologicalMapping input="@../grid" output="@out"/>
  </Node>
</Node>
