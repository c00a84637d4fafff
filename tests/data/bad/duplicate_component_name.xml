<!-- expect: the name 'mass' is already used by a component of /root -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass name="mass" vertexMass="1"/>
  <UniformMass name="mass" totalMass="1"/>
</Node>
