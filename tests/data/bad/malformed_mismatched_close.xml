<!-- expect: malformed XML: closing tag </Nod> does not match <Node>, opened on line 3 -->
<Node name="root">
  <Node name="chain">
    <MechanicalObject position="0 0 0"/>
  </Nod>
</Node>
