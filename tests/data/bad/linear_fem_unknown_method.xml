<!-- expect: 'corotational' is not one of: small large polar svd -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1" tetrahedra="0 1 2 3  1 2 3 4"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronFEMForceField name="fem" method="corotational" youngModulus="1e4" poissonRatio="0.3"/>
</Node>
