<!-- expect: massDensity is not set: give the beam material's density (kg/m^3) -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1"/>
  <MeshTopology lines="0 1"/>
  <BeamFEMForceField youngModulus="4.1e6" radius="0.01"/>
  <BeamMass/>
</Node>
