<!-- expect: frame 0 of /root/frames gets the mass 1.57079635e-316 kg (massDensity 1e-310 kg/m^3 x section area -->
<!-- expect: which is not a positive normal double -->
<!-- rho A L / 2 underflows: the frame is on a beam, its mass is still 0. -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1"/>
  <MeshTopology lines="0 1"/>
  <BeamFEMForceField youngModulus="4.1e6" radius="1e-3"/>
  <BeamMass massDensity="1e-310"/>
</Node>
