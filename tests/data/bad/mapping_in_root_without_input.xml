<!-- expect: a mapping in the root node has no parent state -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <IdentityMapping/>
</Node>
