<!-- expect: template 'Vec1' is not available for <PartialFixedProjectiveConstraint>; available: Vec3d, Rigid3d, Rigid2d -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" template="Vec1" position="0  1"/>
  <PartialFixedProjectiveConstraint template="Vec1" indices="0" fixedDirections="1"/>
</Node>
