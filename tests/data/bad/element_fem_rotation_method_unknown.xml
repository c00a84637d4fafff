<!-- expect: 'qr' is not one of: stable_polar polar -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="2 2 2"/>
  <MechanicalObject/>
  <CorotationalFEMForceField template="Vec3,Hexahedron" rotationMethod="qr" youngModulus="1e5" poissonRatio="0.3"/>
</Node>
