<!-- expect: /root/plate: QuadBendingFEMForceField: youngModulus has 3 values: give one, or one per quad (2) -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0  2 0 0  2 1 0" quads="0 1 2 3  1 4 5 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <QuadBendingFEMForceField name="plate" youngModulus="1000 2000 3000" poissonRatio="0.3" thickness="0.01"/>
</Node>
