<!-- expect: the name 'a/b' holds a '/' -->
<Node name="root">
  <MechanicalObject name="a/b" position="0 0 0"/>
</Node>
