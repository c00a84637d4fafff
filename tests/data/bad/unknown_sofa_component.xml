<!-- expect: unknown component <MultiStepAnimationLoop>: a SOFA component flexgraph does not provide -->
<Node name="root">
  <MultiStepAnimationLoop collisionSteps="2"/>
</Node>
