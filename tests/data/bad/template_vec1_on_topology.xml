<!-- expect: template 'Vec1' names SOFA's 1-D points (Vec1), a state kind flexgraph does not have -->
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <EdgeSetTopologyContainer name="edges" edges="0 1"/>
  <EdgeSetGeometryAlgorithms template="Vec1"/>
</Node>
