<!-- expect: unknown component <LCPConstraintSolver>: a SOFA component flexgraph does not provide -->
<Node name="root">
  <LCPConstraintSolver maxIt="1000"/>
</Node>
