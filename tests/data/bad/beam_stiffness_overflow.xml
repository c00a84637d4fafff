<!-- expect: has the axial stiffness E A / L (N/m) inf -->
<!-- E and the section are valid one by one; E A / L overflows. -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1"/>
  <MeshTopology lines="0 1"/>
  <BeamFEMForceField youngModulus="1e300" radius="1e5"/>
</Node>
