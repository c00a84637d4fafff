<!-- expect: colorField (@/root/cube/fem.elementEnergyDensity) has 6 values: it needs one per vertex or per tetrahedron (3 vertices or 0 tetrahedra) -->
<Node name="root" gravity="0 0 0">
  <StaticSolver/>
  <SparseLDLSolver/>
  <Node name="cube">
    <RegularGridTopology name="grid" n="2 2 2" min="0 0 0" max="1 1 1"/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position"/>
    <TetrahedronHyperelasticityFEMForceField name="fem" topology="@tets" materialName="NeoHookean" ParameterSet="1e5 4e5"/>
  </Node>
  <Node name="sheet">
    <MechanicalObject name="points" position="0 0 0  1 0 0  0 1 0"/>
    <MeshTopology name="surface" triangles="0 1 2"/>
    <OglModel name="visual" colorField="@/root/cube/fem.elementEnergyDensity"/>
  </Node>
</Node>
