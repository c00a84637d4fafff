<!-- expect: bad value for 'nbNodes' (int): must be in [2, 10000000] -->
<Node name="root">
  <RingGenerator name="ring" radius="0.026" nbNodes="1"/>
</Node>
