<!-- expect: index 7 is out of range: /root/dofs has 3 points -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  2 0 0"/>
  <UniformMass vertexMass="1"/>
  <FixedProjectiveConstraint name="anchor" indices="0 7"/>
</Node>
