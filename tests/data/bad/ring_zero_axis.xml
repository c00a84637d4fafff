<!-- expect: axis is zero: give the normal of the ring's plane -->
<Node name="root">
  <RingGenerator name="ring" radius="0.026" nbNodes="40" axis="0 0 0"/>
</Node>
