<!-- expect: maps 2 points but the output /root/copy/points has 3 -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <Node name="copy">
    <MechanicalObject name="points" position="0 0 0  1 0 0  2 0 0"/>
    <IdentityMapping/>
  </Node>
</Node>
