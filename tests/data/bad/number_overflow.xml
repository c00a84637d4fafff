<!-- expect: bad number '1e999' -->
<Node name="root" dt="1e999">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
