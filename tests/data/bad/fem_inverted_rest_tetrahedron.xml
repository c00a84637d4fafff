<!-- expect: tetrahedron 0 is inverted or flat in the rest shape -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1" tetrahedra="0 2 1 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronHyperelasticityFEMForceField name="fem" materialName="NeoHookean" ParameterSet="1e5 4e5"/>
</Node>
