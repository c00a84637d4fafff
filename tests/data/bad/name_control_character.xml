<!-- expect: the name 'a\x09b' holds the control character 0x09 -->
<Node name="root">
  <MechanicalObject name="a&#9;b" position="0 0 0"/>
</Node>
