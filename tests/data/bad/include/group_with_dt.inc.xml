<!-- Helper of include_group_root_attribute.xml: a Group root with an attribute. -->
<Node name="Group" dt="0.1">
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
