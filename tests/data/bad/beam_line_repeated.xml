<!-- expect: line 2 repeats line 0 (frames 1 and 0) -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1  2 0 0 0 0 0 1"/>
  <MeshTopology lines="0 1  1 2  1 0"/>
  <BeamFEMForceField youngModulus="4.1e6" radius="0.01"/>
</Node>
