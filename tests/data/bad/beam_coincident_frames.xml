<!-- expect: frames 0 and 1 coincide at rest: the beam between them has no length -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  0 0 0 0 0 0 1"/>
  <MeshTopology name="topology" lines="0 1"/>
  <BeamFEMForceField youngModulus="4.1e6" radius="0.01"/>
</Node>
