<!-- expect: MooneyRivlin ParameterSet is [c1 c2 k0] (Pa): it needs 3 values, got 2 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1" tetrahedra="0 1 2 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronHyperelasticityFEMForceField name="fem" materialName="MooneyRivlin" ParameterSet="1e5 2e4"/>
</Node>
