<!-- expect: a projective constraint removes independent DOFs, so put it on the state the mapping reads (/root/dofs) -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <Node name="copy">
    <MechanicalObject/>
    <IdentityMapping/>
    <FixedProjectiveConstraint indices="0"/>
  </Node>
</Node>
