<!-- expect: template Rigid3d does not match the state /root/points (Vec3d) -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="points" position="0 0 0  1 0 0"/>
  <MeshTopology name="topology" lines="0 1"/>
  <BeamFEMForceField template="Rigid3d" youngModulus="4.1e6" radius="0.01"/>
</Node>
