<!-- expect: bad value for 'restScale' (double): must be 1: flexgraph does not scale rest positions -->
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0" restScale="0.97"/>
</Node>
