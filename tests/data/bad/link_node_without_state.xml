<!-- expect: link object2="@Empty" names node /root/Empty, which holds no MechanicalState -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass totalMass="1"/>
  <Node name="Empty"/>
  <StiffSpringForceField object1="@dofs" object2="@Empty" springsIndices1="0" springsIndices2="0"/>
</Node>
