<!-- expect: springs join points of one kind; /root/a/dofs is Vec1d but /root/b/dofs is Vec3d -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Node name="a"><MechanicalObject name="dofs" template="Vec1" position="0  1"/></Node>
  <Node name="b"><MechanicalObject name="dofs" position="0 0 0  1 0 0"/></Node>
  <SpringForceField object1="@a/dofs" object2="@b/dofs" indices1="0" indices2="1" stiffness="10"/>
</Node>
