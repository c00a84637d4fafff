<!-- expect: expected a multiple of 3 numbers (list of Rigid2), got 4 -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="frames" template="Rigid2" position="0 0 0  1"/>
  <UniformMass totalMass="1"/>
</Node>
