<!-- expect: already has an ODE solver; use one per node -->
<Node name="root">
  <EulerImplicitSolver name="implicit"/>
  <StaticSolver name="static"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
