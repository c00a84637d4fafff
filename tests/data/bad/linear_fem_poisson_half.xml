<!-- expect: every value must be in [0, 0.5) (SOFA replaces others by 0.45 with a warning; flexgraph refuses them), got 0.5 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1" tetrahedra="0 1 2 3  1 2 3 4"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronFEMForceField name="fem" youngModulus="1e4" poissonRatio="0.5"/>
</Node>
