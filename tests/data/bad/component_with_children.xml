<!-- expect: <SparseLDLSolver> is inside <EulerImplicitSolver>, which cannot hold elements -->
<!-- The solver's tag lacks its '/>': the linear solver and the state would be swallowed. -->
<Node name="root">
  <EulerImplicitSolver name="solver">
    <SparseLDLSolver/>
    <MechanicalObject name="dofs" position="0 0 0"/>
  </EulerImplicitSolver>
</Node>
