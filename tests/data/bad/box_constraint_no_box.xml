<!-- expect: /root/fixed: BoxConstraint: no box given -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass totalMass="1"/>
  <BoxConstraint name="fixed"/>
</Node>
