<!-- expect: /root/plate: QuadBendingFEMForceField: quad 1 (nodes 1 4 5 6) is not convex in the rest shape -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0  2 0 0  2 1 0  1.8 0.2 0"
                quads="0 1 2 3  1 4 5 6"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <QuadBendingFEMForceField name="plate" youngModulus="1000" poissonRatio="0.3" thickness="0.01"/>
</Node>
