<!-- expect: already maps into: a state has one mapping -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <Node name="copy">
    <MechanicalObject name="points" position="0 0 0  1 0 0"/>
    <IdentityMapping name="first"/>
    <IdentityMapping name="second"/>
  </Node>
</Node>
