<!-- expect: startDirection is zero or parallel to axis -->
<Node name="root">
  <RingGenerator name="ring" radius="0.026" nbNodes="40" axis="0 0 2" startDirection="0 0 1"/>
</Node>
