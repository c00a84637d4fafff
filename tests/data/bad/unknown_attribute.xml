<!-- expect: unknown attribute 'totalMas' of <UniformMass>; did you mean 'totalMass'? -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass name="mass" totalMas="1"/>
</Node>
