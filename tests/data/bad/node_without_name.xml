<!-- expect: /root/unnamed/MechanicalObjct: unknown component <MechanicalObjct>; did you mean 'MechanicalObject'? -->
<Node name="root">
  <Node>
    <MechanicalObjct position="0 0 0"/>
  </Node>
</Node>
