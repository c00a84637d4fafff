<!-- expect: malformed XML: bad attribute (write name="value", with quotes) in <MechanicalObject> -->
<!-- Attribute values must be quoted. -->
<Node name="root">
  <MechanicalObject name="dofs" position=0 0 0/>
</Node>
