<!-- expect: malformed XML: closing tag does not match the open element -->
<Node name="root">
  <Node name="chain">
    <MechanicalObject position="0 0 0"/>
  </Nod>
</Node>
