<!-- expect: Pyramid 0 (nodes 0 1 2 3 4) in the rest shape: det(dX/dxi) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0  0.5 0.5 0" pyramids="0 1 2 3 4"/>
  <MechanicalObject position="@mesh.position"/>
  <CorotationalFEMForceField template="Vec3,Pyramid" youngModulus="1e5" poissonRatio="0.3"/>
</Node>
