<!-- expect: template 'Vec4d' is not available for <MechanicalObject>; available: Vec3d, Rigid3d -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" template="Vec4d" position="0 0 0 0"/>
</Node>
