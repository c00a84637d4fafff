<!-- expect: a closed ring spans 360 degrees, but arcAngle is 180; set closed="false" for an arc -->
<Node name="root">
  <RingGenerator name="ring" radius="0.026" nbNodes="40" arcAngle="180" closed="true"/>
</Node>
