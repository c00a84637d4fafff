<!-- expect: its input /root/b/dofs is animated by another ODE solver (or none); put both under one solver -->
<Node name="root">
  <Node name="a"><EulerImplicitSolver/> <SparseLDLSolver/> <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
    <UniformMass vertexMass="1"/>
    <Node name="joined">
      <MechanicalObject/>
      <SubsetMultiMapping input="@../dofs @/root/b/dofs" indexPairs="0 0  1 1"/>
    </Node>
  </Node>
  <Node name="b"><EulerImplicitSolver/> <SparseLDLSolver/> <MechanicalObject name="dofs" position="2 0 0  3 0 0"/>
    <UniformMass vertexMass="1"/>
  </Node>
</Node>
