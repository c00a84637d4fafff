<!-- expect: bad value for 'youngModulus' (list of scalar): every value must be a finite number > 0 (Pa), got 0 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1" tetrahedra="0 1 2 3  1 2 3 4"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronFEMForceField name="fem" youngModulus="0" poissonRatio="0.3"/>
</Node>
