<!-- expect: this mapping maps Vec3d,Vec3d -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1"/>
  <Node name="points">
    <MechanicalObject position="0 0 0  1 0 0"/>
    <BarycentricMapping/>
  </Node>
</Node>
