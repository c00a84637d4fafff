<!-- Helper of include_cycle.xml: closes the cycle. -->
<Node name="partB">
  <UniformMass vertexMass="1"/>
  <include href="cycle_a.inc.xml"/>
</Node>
