<!-- expect: youngModulus has 2 values: give one, or one per element (1) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1  1 0 1  0 1 1" prisms="0 1 2 3 4 5"/>
  <MechanicalObject position="@mesh.position"/>
  <LinearSmallStrainFEMForceField template="Vec3,Prism" youngModulus="1e5 2e5" poissonRatio="0.3"/>
</Node>
