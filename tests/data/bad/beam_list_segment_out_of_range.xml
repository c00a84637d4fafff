<!-- expect: listSegment names line 2 but /root/topology has 2 lines -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1  2 0 0 0 0 0 1"/>
  <MeshTopology name="topology" lines="0 1  1 2"/>
  <BeamFEMForceField youngModulus="4.1e6" radius="0.01" listSegment="0 2"/>
</Node>
