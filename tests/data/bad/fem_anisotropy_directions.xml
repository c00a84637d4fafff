<!-- expect: AnisotropyDirections is set, but ArrudaBoyce is isotropic -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1" tetrahedra="0 1 2 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <StandardTetrahedralFEMForceField name="fem" ParameterSet="3448.2759 31034.483" AnisotropyDirections="1 0 0"/>
</Node>
