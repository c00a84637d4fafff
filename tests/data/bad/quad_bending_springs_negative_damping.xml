<!-- expect: bad value for 'damping' (double): must be >= 0 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  2 0 0  0 1 0  1 1 0  2 1 0" quads="0 1 4 3  1 2 5 4"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <QuadBendingSprings name="bend" damping="-1"/>
</Node>
