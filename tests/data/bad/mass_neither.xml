<!-- expect: no mass given: set vertexMass or totalMass -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass name="mass"/>
</Node>
