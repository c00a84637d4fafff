<!-- expect: computeVonMisesStress=1 (corotated strain) needs a corotated method -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1" tetrahedra="0 1 2 3  1 2 3 4"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronFEMForceField name="fem" method="small" computeVonMisesStress="1" youngModulus="1e4" poissonRatio="0.3"/>
</Node>
