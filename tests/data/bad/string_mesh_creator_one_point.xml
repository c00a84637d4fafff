<!-- expect: bad value for 'resolution' (int): must be in [2, 4194304] -->
<Node name="root">
  <StringMeshCreator name="loader" resolution="1"/>
</Node>
