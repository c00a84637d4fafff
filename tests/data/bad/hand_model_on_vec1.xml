<!-- expect: is Vec1d: a hand is drawn at a 3-D point (Vec3d) or frame (Rigid3d) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" template="Vec1" position="0"/>
  <UniformMass vertexMass="1"/>
  <HandModel/>
</Node>
