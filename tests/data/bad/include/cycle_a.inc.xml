<!-- Helper of include_cycle.xml: includes cycle_b, which includes this file again. -->
<Node name="partA">
  <MechanicalObject name="dofs" position="0 0 0"/>
  <include href="cycle_b.inc.xml"/>
</Node>
