<!-- expect: bad value for 'resolution' (int): must be in [2, 10000000] -->
<Node name="root">
  <StringMeshCreator name="loader" resolution="1"/>
</Node>
