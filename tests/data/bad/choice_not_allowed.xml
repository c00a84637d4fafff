<!-- expect: 'sometimes' is not one of: auto off -->
<Node name="root">
  <StaticSolver loadStepping="sometimes"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
