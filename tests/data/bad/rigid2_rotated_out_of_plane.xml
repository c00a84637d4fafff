<!-- expect: a Rigid2d frame turns in the plane z = 0: only a rotation about z (the third angle) can place it -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="frames" template="Rigid2d" position="0 0 0" rotation="10 0 0"/>
  <UniformMass totalMass="1"/>
</Node>
