<!-- expect: /root/mesh has neither triangles nor quads -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0" edges="0 1  1 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangleBendingSprings name="bend"/>
</Node>
