<!-- expect: template 'Vec6d' names SOFA's 6-D vectors (Vec6d), a state kind flexgraph does not have: flexgraph's states are Vec1d, Vec2d and Vec3d (1-, 2- and 3-D points), Rigid2d and Rigid3d (2-D and 3-D rigid frames) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" template="Vec6d" position="0 0 0 0 0 0  1 0 0 0 0 0"/>
</Node>
