<!-- expect: bad value for 'stiffness' (double): must be >= 0 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0" triangles="0 1 2  0 2 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangularBendingSprings name="bend" stiffness="-300" damping="1"/>
</Node>
