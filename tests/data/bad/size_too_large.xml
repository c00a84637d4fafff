<!-- expect: bad value for 'size' (int): must be in [0, 10000000] -->
<!-- Found by the fuzzer: a state of 400 million points exhausted memory before any check. -->
<Node name="root">
  <MechanicalObject size="400000000"/>
</Node>
