<!-- expect: 'svd' is not one of: qr large polar polar2 none linear small -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1" tetrahedra="0 1 2 3  1 2 3 4"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <FastTetrahedralCorotationalForceField name="fem" method="svd" youngModulus="1e4" poissonRatio="0.3"/>
</Node>
