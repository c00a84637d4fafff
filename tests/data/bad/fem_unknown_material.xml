<!-- expect: 'Ogden' is not one of: ArrudaBoyce NeoHookean MooneyRivlin StVenantKirchhoff -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1" tetrahedra="0 1 2 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronHyperelasticityFEMForceField name="fem" materialName="Ogden" ParameterSet="1 2"/>
</Node>
