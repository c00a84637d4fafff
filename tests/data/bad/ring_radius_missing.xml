<!-- expect: radius is not set: give the centre-line radius (m) -->
<Node name="root">
  <RingGenerator name="ring" nbNodes="40"/>
</Node>
