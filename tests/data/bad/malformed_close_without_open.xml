<!-- expect: malformed XML: closing tag </Node> with no element open -->
<Node name="root">
  <MechanicalObject position="0 0 0"/>
</Node>
</Node>
