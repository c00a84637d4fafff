<!-- expect: template 'Vec2d' names SOFA's 2-D points (Vec2d), a state kind flexgraph does not have: flexgraph's states are Vec3d (3-D points) and Rigid3d (3-D rigid frames) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" template="Vec2d" position="0 0  1 0"/>
</Node>
