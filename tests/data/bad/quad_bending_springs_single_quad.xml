<!-- expect: /root/mesh has no edge shared by two quads: no bending spring -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <QuadBendingSprings name="bend" stiffness="2000" damping="1"/>
</Node>
