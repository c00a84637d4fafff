<!-- expect: quaternion (qx qy qz qw) has norm 1.02; a Rigid3 orientation must be a unit quaternion (within 1e-2: those are normalised) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="frames" template="Rigid3d" position="0 0 0  0 0 0 1.005
                                                                 1 0 0  0 0 0 1.02"/>
</Node>
