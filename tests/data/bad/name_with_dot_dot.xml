<!-- expect: the name '..' holds ".." -->
<Node name="root">
  <Node name="..">
    <MechanicalObject position="0 0 0"/>
  </Node>
</Node>
