<!-- expect: no Vec3 state tagged 'meca' in node /root/heat or its ancestors -->
<Node name="root" gravity="0 0 0">
  <MeshTopology name="mesh" tetrahedra="0 1 2 3"/>
  <MechanicalObject name="geometry" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <Node name="heat">
    <StaticSolver/>
    <SparseLDLSolver/>
    <MechanicalObject name="u" template="Vec1" position="0 0 0 1"/>
    <TetrahedronDiffusionFEMForceField name="diffusion" topology="@../mesh"/>
  </Node>
</Node>
