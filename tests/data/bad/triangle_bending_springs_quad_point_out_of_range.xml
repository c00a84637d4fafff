<!-- expect: quad 1 uses point 9, but /root/dofs has 6 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" quads="0 1 4 3  1 2 9 4"/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  2 0 0  0 1 0  1 1 0  2 1 0"/>
  <TriangleBendingSprings name="bend"/>
</Node>
