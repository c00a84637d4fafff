<!-- expect: has no prisms -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="2 2 2"/>
  <MechanicalObject/>
  <LinearSmallStrainFEMForceField template="Vec3,Prism" youngModulus="1e5" poissonRatio="0.3"/>
</Node>
