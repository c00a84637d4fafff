<!-- expect: 'VerondaWestman' is not one of: ArrudaBoyce NeoHookean MooneyRivlin StVenantKirchhoff -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1" tetrahedra="0 1 2 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <StandardTetrahedralFEMForceField name="fem" materialName="VerondaWestman" ParameterSet="1000 10 1e5"/>
</Node>
