<!-- expect: node /root has more than one topology (lines, surface); choose one with a link -->
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1  1 1 0 0 0 0 1"/>
  <MeshTopology name="lines" lines="0 1  1 2"/>
  <MeshTopology name="surface" triangles="0 1 2"/>
  <BeamFEMForceField youngModulus="4.1e6" radius="0.01"/>
</Node>
