<!-- expect: bad value for 'radius' (double): must be > 0 -->
<Node name="root">
  <RingGenerator name="ring" radius="-0.026" nbNodes="40"/>
</Node>
