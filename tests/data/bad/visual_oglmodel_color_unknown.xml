<!-- expect: must be a colour name -->
<!-- expect: not 'lightgreen'; did you mean 'lightgr -->
<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" color="lightgreen"/>
</Node>
