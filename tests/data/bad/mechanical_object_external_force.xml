<!-- expect: externalForce 1 is not zero: flexgraph's states take no external force -->
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0" externalForce="0 0 0  0 -1 0"/>
</Node>
