<!-- expect: inputs /root/a/frame (Rigid3d) and /root/b/points (Vec3d) are of different kinds -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <Node name="a"><MechanicalObject template="Rigid3d" name="frame" position="0 0 0 0 0 0 1"/></Node>
  <Node name="b"><MechanicalObject name="points" position="2 0 0  3 0 0"/></Node>
  <Node name="joined">
    <MechanicalObject/>
    <SubsetMultiMapping template="Rigid3d,Vec3d" input="@../a/frame @../b/points" indexPairs="0 0  1 1"/>
  </Node>
</Node>
