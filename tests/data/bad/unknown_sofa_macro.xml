<!-- expect: unknown component <CGImplicit>: one of SOFA's XML macros (examples/Objects/CGImplicit.xml in SOFA's data folder), not found on the data search path -->
<Node name="root">
  <MechanicalObject position="0 0 0"/>
  <CGImplicit iterations="25"/>
</Node>
