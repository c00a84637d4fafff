<!-- expect: bad number '1.0abc' -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass name="mass" totalMass="1.0abc"/>
</Node>
