<!-- expect: triangle 1 uses point 7, but /root/dofs has 4 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" triangles="0 1 2  1 7 2"/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  1 1 0"/>
  <TriangleBendingSprings name="bend"/>
</Node>
