<!-- expect: force has 3 values but position has 2 -->
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0" force="0 0 0  0 0 0  0 0 0"/>
</Node>
