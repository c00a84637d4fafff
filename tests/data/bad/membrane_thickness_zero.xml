<!-- expect: bad value for 'thickness' (double): must be > 0 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0" triangles="0 1 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangleFEMForceField name="fem" youngModulus="5000" poissonRatio="0.3" thickness="0"/>
</Node>
