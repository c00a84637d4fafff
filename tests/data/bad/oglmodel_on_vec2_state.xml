<!-- expect: is Vec2d: a surface is drawn on 3-D points (Vec3d) or frame origins (Rigid3d) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" template="Vec2" position="0 0  1 0  0 1"/>
  <UniformMass vertexMass="1"/>
  <OglModel triangles="0 1 2"/>
</Node>
