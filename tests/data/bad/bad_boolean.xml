<!-- expect: bad boolean 'maybe' (expected 0/1 or true/false) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <FixedProjectiveConstraint fixAll="maybe"/>
</Node>
