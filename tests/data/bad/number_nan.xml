<!-- expect: bad number 'nan' -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 nan 0"/>
  <UniformMass name="mass" totalMass="1"/>
</Node>
