<!-- expect: a closed ring needs at least 3 frames, got 2 -->
<Node name="root">
  <RingGenerator name="ring" radius="0.026" nbNodes="2"/>
</Node>
