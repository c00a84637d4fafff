<!-- expect: fixedDirections has 4 flags; a Rigid2d point has 3 DOFs, one flag each -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="frames" template="Rigid2" position="0 0 0"/>
  <UniformMass totalMass="1"/>
  <PartialFixedProjectiveConstraint fixedDirections="1 1 0 1"/>
</Node>
