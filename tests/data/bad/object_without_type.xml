<!-- expect: <Object> needs a type attribute -->
<Node name="root">
  <Object name="dofs" position="0 0 0"/>
</Node>
