<!-- expect: the root <Node name="Group"> of an included file takes no attributes but 'name' -->
<!-- expect-in: include/group_with_dt.inc.xml -->
<Node name="root">
  <include href="include/group_with_dt.inc.xml"/>
</Node>
