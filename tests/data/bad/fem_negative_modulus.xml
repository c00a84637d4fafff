<!-- expect: mu (ParameterSet[0], shear modulus) must be > 0 Pa -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1" tetrahedra="0 1 2 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronHyperelasticityFEMForceField name="fem" materialName="NeoHookean" ParameterSet="-1e5 4e5"/>
</Node>
