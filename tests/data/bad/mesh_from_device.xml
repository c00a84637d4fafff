<!-- expect: /dev/zero: cannot open the mesh file (not a regular file: a FIFO, socket or device) -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="/dev/zero"/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>
