<!-- expect: unknown attribute 'vertexMas' of <UniformMass>; did you mean 'vertexMass'? -->
<!-- expect-in: include/bad_mass.inc.xml -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <include href="include/bad_mass.inc.xml"/>
</Node>
