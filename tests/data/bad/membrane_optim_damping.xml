<!-- expect: bad value for 'damping' (double): only 0 is supported: SOFA's damping ratio is not implemented -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0" triangles="0 1 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangularFEMForceFieldOptim name="fem" youngModulus="600" poissonRatio="0.3" damping="0.1"/>
</Node>
