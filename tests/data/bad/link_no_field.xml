<!-- expect: /root/box has no field 'nofield' -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <BoxROI name="box" box="-1 -1 -1  0.5 1 1"/>
  <FixedProjectiveConstraint indices="@box.nofield"/>
</Node>
