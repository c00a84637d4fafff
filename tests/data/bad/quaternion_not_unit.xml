<!-- expect: a Rigid3 orientation must be a unit quaternion -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="frames" template="Rigid3d" position="0 0 0  0 0 0 2"/>
</Node>
