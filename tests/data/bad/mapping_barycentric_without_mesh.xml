<!-- expect: no topology in the context of the input /root/dofs -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <Node name="embedded">
    <MechanicalObject position="0.5 0 0"/>
    <BarycentricMapping/>
  </Node>
</Node>
