<!-- expect: youngModulus has 2 values: give one, or one per triangle (3) -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  1 1 0  2 1 0" triangles="0 1 2  1 3 2  1 4 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangularFEMForceField name="fem" youngModulus="60 70" poissonRatio="0.3"/>
</Node>
