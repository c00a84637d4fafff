<!-- expect: bad value for 'rayleighMass' (double) -->
<!-- Negative Rayleigh damping would feed energy in. -->
<Node name="root" gravity="0 0 -9.81">
  <BDFOdeSolver name="solver" order="2" rayleighMass="-0.1"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
