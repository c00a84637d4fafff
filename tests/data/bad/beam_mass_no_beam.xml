<!-- expect: no beam force field found in node /root or its ancestors; add one or set 'beam' -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1"/>
  <BeamMass massDensity="1100"/>
</Node>
