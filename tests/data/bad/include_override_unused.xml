<!-- expect: the override 'dofs__velocity' of <include href='include/group_dofs.inc.xml'> replaces nothing: no component named 'dofs' of the included file writes 'velocity' -->
<Node name="root">
  <include href="include/group_dofs.inc.xml" dofs__position="1 2 3" dofs__velocity="0 1 0"/>
</Node>
