<!-- expect: the inertia of a Rigid2Mass must be positive -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="frames" template="Rigid2" position="0 0 0"/>
  <UniformMass vertexMass="1 1 0"/>
</Node>
