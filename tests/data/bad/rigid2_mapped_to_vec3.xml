<!-- expect: maps /root/frames/dofs (Rigid2d) to /root/frames/points/MechanicalObject (Vec3d); this mapping maps Rigid3d,Vec3d, Rigid3d,Rigid3d or Rigid2d,Vec2d -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Node name="frames">
    <MechanicalObject name="dofs" template="Rigid2" position="0 0 0"/>
    <UniformMass totalMass="1"/>
    <Node name="points">
      <MechanicalObject position="1 0 0"/>
      <RigidMapping/>
    </Node>
  </Node>
</Node>
