<!-- expect: the trajectory /root/traj is Rigid3d but this controller is Vec3d -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="hand" position="0 0 0"/>
  <Trajectory name="traj" template="Rigid3d" times="0" positions="0 0 0 0 0 0 1"/>
  <HandController template="Vec3d" trajectory="@traj" stiffness="3e10"/>
</Node>
