<!-- expect: no trajectory found in node /root or its ancestors -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="hand" position="0 0 0"/>
  <HandController stiffness="3e10"/>
</Node>
