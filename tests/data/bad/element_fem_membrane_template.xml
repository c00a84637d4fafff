<!-- expect: template 'Vec3,Triangle' is not available for <CorotationalFEMForceField> -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0" triangles="0 1 2"/>
  <MechanicalObject position="@mesh.position"/>
  <CorotationalFEMForceField template="Vec3,Triangle" youngModulus="1e5" poissonRatio="0.3"/>
</Node>
