<!-- expect: has no lines: a beam needs lines -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1  2 0 0 0 0 0 1"/>
  <MeshTopology name="topology" triangles="0 1 2"/>
  <BeamFEMForceField youngModulus="4.1e6" radius="0.01"/>
</Node>
