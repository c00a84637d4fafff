<!-- expect: bad_base64.vtu:5: the data of Points: bad base64 at character 10 -->
<Node name="root">
  <MeshVTKLoader name="loader" filename="mesh/bad_base64.vtu"/>
</Node>
