<!-- expect: rotationMethod -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="2 2 2"/>
  <MechanicalObject/>
  <CorotationalFEMForceField template="Vec3,Hexahedron" rotationMethod="hexahedron" youngModulus="1e5" poissonRatio="0.3"/>
</Node>
