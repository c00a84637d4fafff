<!-- expect: endTime 0.015 s with dt 0.01 s is 1.5 steps, not a whole number of steps -->
<Node name="root" dt="0.01" endTime="0.015">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
