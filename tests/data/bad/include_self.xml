<!-- expect: cyclic include of 'include_self.xml' -->
<Node name="root">
  <Node name="child">
    <include href="include_self.xml"/>
  </Node>
</Node>
