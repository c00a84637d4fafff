<!-- expect: line 1 joins frame 1 to itself -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1"/>
  <MeshTopology lines="0 1  1 1"/>
  <BeamFEMForceField youngModulus="4.1e6" radius="0.01"/>
</Node>
