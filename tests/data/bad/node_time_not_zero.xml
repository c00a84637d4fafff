<!-- expect: bad value for 'time' (double): must be 0: flexgraph runs start at t = 0 -->
<Node name="root" time="2">
  <MechanicalObject position="0 0 0"/>
</Node>
