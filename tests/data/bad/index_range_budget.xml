<!-- expect: the ranges of this scene expand to more than 50000000 indices in all -->
<!-- Ranges let a few bytes stand for millions of indices: a scene has a total budget. -->
<Node name="root">
  <FixedProjectiveConstraint name="f1" indices="0-9999999"/>
  <FixedProjectiveConstraint name="f2" indices="0-9999999"/>
  <FixedProjectiveConstraint name="f3" indices="0-9999999"/>
  <FixedProjectiveConstraint name="f4" indices="0-9999999"/>
  <FixedProjectiveConstraint name="f5" indices="0-9999999"/>
  <FixedProjectiveConstraint name="f6" indices="0-9999999"/>
</Node>
