<!-- expect: <MechanicalObject> holds text; values are written as attributes -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs">0 0 0  1 0 0</MechanicalObject>
</Node>
