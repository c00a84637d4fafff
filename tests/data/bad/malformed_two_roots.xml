<!-- expect: a second top-level element <Node> -->
<Node name="root">
  <MechanicalObject position="0 0 0"/>
</Node>
<Node name="second"/>
