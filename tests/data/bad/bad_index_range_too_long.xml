<!-- expect: index range '0-4000000000' makes the list longer than 10000000 indices -->
<!-- Ranges expand: a few characters must not ask for gigabytes. -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <FixedProjectiveConstraint indices="0-4000000000"/>
</Node>
