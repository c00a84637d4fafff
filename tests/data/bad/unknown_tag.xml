<!-- expect: unknown component <MechanicalObjct>; did you mean 'MechanicalObject'? -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObjct name="dofs" position="0 0 0"/>
</Node>
