<!-- expect: turns on SOFA's plasticity, which flexgraph does not provide -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1" tetrahedra="0 1 2 3  1 2 3 4"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronFEMForceField name="fem" youngModulus="1e4" poissonRatio="0.3" plasticMaxThreshold="0.5"/>
</Node>
