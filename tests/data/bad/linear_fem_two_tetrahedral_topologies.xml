<!-- expect: node /root has 2 topologies (a, b), 2 of them with tetrahedra; choose one with a link -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1"/>
  <MeshTopology name="a" tetrahedra="0 1 2 3"/>
  <MeshTopology name="b" tetrahedra="1 2 3 4"/>
  <TetrahedronFEMForceField name="fem" youngModulus="1e4" poissonRatio="0.3"/>
</Node>
