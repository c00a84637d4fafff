<!-- expect: no mass on -->
<Node name="root">
  <EulerExplicitSolver/>
  <MechanicalObject position="0 0 0  1 0 0"/>
  <SpringForceField spring="0 1 10 0 1"/>
</Node>
