<!-- expect: plugin 'SoftRobots' not found -->
<Node name="root">
  <RequiredPlugin name="Sofa.Component.Mass"/>
  <RequiredPlugin name="SoftRobots"/>
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
