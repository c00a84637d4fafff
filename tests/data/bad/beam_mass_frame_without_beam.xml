<!-- expect: frame 2 of /root/frames is on no beam of /root/beam, so it has no mass -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1  2 0 0 0 0 0 1"/>
  <MeshTopology lines="0 1"/>
  <BeamFEMForceField name="beam" youngModulus="4.1e6" radius="0.01"/>
  <BeamMass massDensity="1100"/>
</Node>
