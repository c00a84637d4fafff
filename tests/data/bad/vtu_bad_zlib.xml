<!-- expect: bad_zlib.vtu:5: Points, compressed block 0 is not a valid zlib stream -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh/bad_zlib.vtu"/>
</Node>
