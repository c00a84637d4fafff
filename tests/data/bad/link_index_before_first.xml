<!-- expect: unresolved link position="@[-2].position": '[-2]' goes before the first object of node /root/body (1 object precede this one) -->
<Node name="root">
  <Node name="body">
    <MechanicalObject name="a" position="0 0 0"/>
    <MechanicalObject name="b" position="@[-2].position"/>
  </Node>
</Node>
