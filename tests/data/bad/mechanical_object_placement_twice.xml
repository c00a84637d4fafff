<!-- expect: write either 'rotation' or SOFA's old names of its parts (rx...), not both -->
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0" rotation="0 0 90" ry="30"/>
</Node>
