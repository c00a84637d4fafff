<!-- expect: bad value for 'order' (unsigned): must be in [1, 6] -->
<!-- Order 0 is no formula at all (it would not use the past state). -->
<Node name="root" gravity="0 0 -9.81">
  <BDFOdeSolver name="solver" order="0"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
