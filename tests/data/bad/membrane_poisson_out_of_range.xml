<!-- expect: poissonRatio must be in (-1, 0.5] for plane stress, not 0.7 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0" triangles="0 1 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangularFEMForceField name="fem" youngModulus="60" poissonRatio="0.7"/>
</Node>
