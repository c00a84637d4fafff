<!-- expect: triangles 0 and 1 around the edge 0 1 give a spring of zero rest length between points 2 and 3 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0.5 1 0  0.5 1 0" triangles="0 1 2  1 0 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangleBendingSprings name="bend" stiffness="10"/>
</Node>
