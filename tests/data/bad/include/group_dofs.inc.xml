<!-- Helper of include_override_unused.xml: a Group fragment with a state. -->
<Node name="Group">
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
