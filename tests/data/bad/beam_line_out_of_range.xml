<!-- expect: line 1 of /root/topology uses frame 5 but /root/frames has 3 frames -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1  2 0 0 0 0 0 1"/>
  <MeshTopology name="topology" lines="0 1  1 5"/>
  <BeamFEMForceField youngModulus="4.1e6" radius="0.01"/>
</Node>
