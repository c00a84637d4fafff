<!-- expect: a <Node> needs a name -->
<Node name="root">
  <Node>
    <MechanicalObject position="0 0 0"/>
  </Node>
</Node>
