<!-- expect: subpartSolve -->
<!-- expect: must be false: flexgraph has no partial solve -->
<Node name="root">
  <EulerImplicitSolver/>
  <BTDLinearSolver subpartSolve="true"/>
  <MechanicalObject template="Rigid3d" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1"/>
  <UniformMass vertexMass="1 1 0.01 0 0 0 0.1 0 0 0 0.1"/>
</Node>
