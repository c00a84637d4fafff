<!-- expect: maps /root/body (Rigid3d) to /root/points/MechanicalObject (Vec1d); this mapping maps Rigid3d,Vec3d, Rigid3d,Rigid3d or Rigid2d,Vec2d -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="body" template="Rigid3d" position="0 0 0 0 0 0 1"/>
  <UniformMass vertexMass="1"/>
  <Node name="points">
    <MechanicalObject template="Vec1"/>
    <RigidMapping initialPoints="1 0 0"/>
  </Node>
</Node>
