<!-- expect: youngModulus must be > 0, not 0 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0" triangles="0 1 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangleFEMForceField name="fem" youngModulus="0" poissonRatio="0.3"/>
</Node>
