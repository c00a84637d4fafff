<!-- expect: malformed XML: closing tag </Nod> does not match <Node>, opened on line 6 -->
<!-- The scan for the bad closing tag skips a comment holding tags, a CDATA
     section and an attribute value holding '>' and '</Node>'. -->
<Node name="root">
  <!-- <Node name="commented"> </Nod> -->
  <Node name="chain" tags="a > b </Node>">
    <![CDATA[ </Node> <Node> ]]>
    <MechanicalObject position="0 0 0"/>
  </Nod>
</Node>
