<!-- expect: template Vec1d does not match the state /root/heat/u (Vec3d) -->
<Node name="root" gravity="0 0 0">
  <MeshTopology name="mesh" tetrahedra="0 1 2 3"/>
  <MechanicalObject name="geometry" tags="meca" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <Node name="heat">
    <StaticSolver/>
    <SparseLDLSolver/>
    <MechanicalObject name="u" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
    <TetrahedronDiffusionFEMForceField name="diffusion" template="Vec1" topology="@../mesh"/>
  </Node>
</Node>
