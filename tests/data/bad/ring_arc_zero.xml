<!-- expect: bad value for 'arcAngle' (double): must be in (0, 360] -->
<Node name="root">
  <RingGenerator name="ring" radius="0.026" nbNodes="10" arcAngle="0" closed="false"/>
</Node>
