<!-- expect: write the element with template= -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0  0.5 0.5 1  0 0 2" pyramids="0 1 2 3 4" tetrahedra="0 1 3 5"/>
  <MechanicalObject position="@mesh.position"/>
  <CorotationalFEMForceField youngModulus="1e5" poissonRatio="0.3"/>
</Node>
