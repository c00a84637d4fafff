<!-- expect: template 'Vec2d' is not available for <MechanicalObject>; available: Vec3d, Rigid3d -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" template="Vec2d" position="0 0  1 0"/>
</Node>
