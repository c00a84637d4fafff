<!-- expect: unknown component <BoxConstraint>: one of SOFA's XML macros (examples/Objects/BoxConstraint.xml in SOFA's data folder), not found on the data search path -->
<Node name="root">
  <MechanicalObject position="0 0 0"/>
  <BoxConstraint box="-1 -1 -1 1 1 1"/>
</Node>
