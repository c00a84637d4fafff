<!-- expect: bad value for 'order' (unsigned): must be in [1, 6] -->
<!-- BDF formulas above order 6 are not zero-stable: their parasitic roots
     grow without bound whatever the step, so SOFA's "any order" is limited here. -->
<Node name="root" gravity="0 0 -9.81">
  <BDFOdeSolver name="solver" order="7"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <FixedProjectiveConstraint indices="0"/>
</Node>
