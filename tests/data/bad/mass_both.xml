<!-- expect: give vertexMass or totalMass, not both -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass name="mass" vertexMass="1" totalMass="2"/>
</Node>
