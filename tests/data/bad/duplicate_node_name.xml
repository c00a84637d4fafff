<!-- expect: the name 'body' is already used by a child node of /root -->
<Node name="root">
  <Node name="body"/>
  <Node name="body"/>
</Node>
