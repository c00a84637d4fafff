<!-- expect: radius 1e-200 m and radiusInner 0 m give a section area pi (r^2 - ri^2) of 0 m^2 -->
<!-- r^2 underflows to 0: the radius is positive, the section is not. -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1"/>
  <MeshTopology lines="0 1"/>
  <BeamFEMForceField youngModulus="4.1e6" radius="1e-200"/>
  <BeamMass massDensity="1000"/>
</Node>
