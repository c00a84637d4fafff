<!-- expect: is not valid UTF-8 (byte 0xFF at offset 1) -->
<Node name="root">
  <MechanicalObject name="aÿb" position="0 0 0"/>
</Node>
