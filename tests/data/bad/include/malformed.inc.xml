<!-- Helper of include_malformed.xml: the <Node> is never closed. -->
<Node name="part">
  <MechanicalObject name="dofs" position="0 0 0"/>
