<!-- expect: SOFA's <Attribute type="NAME"> holds exactly one <Data value="VALUE"/> -->
<Node name="root">
  <MechanicalObject>
    <Attribute type="position"><Data/></Attribute>
  </MechanicalObject>
</Node>
