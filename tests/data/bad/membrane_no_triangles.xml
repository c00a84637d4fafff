<!-- expect: /root/mesh has no triangles -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0" edges="0 1  1 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangularFEMForceField name="fem" youngModulus="60" poissonRatio="0.3"/>
</Node>
