<!-- expect: truncated.stl: byte 80: binary STL declares 2 facets -->
<Node name="root">
  <MeshSTLLoader name="loader" filename="mesh/truncated.stl"/>
</Node>
