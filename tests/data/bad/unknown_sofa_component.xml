<!-- expect: unknown component <PrecomputedConstraintCorrection>: a SOFA component flexgraph does not provide -->
<Node name="root">
  <PrecomputedConstraintCorrection recompute="true"/>
</Node>
