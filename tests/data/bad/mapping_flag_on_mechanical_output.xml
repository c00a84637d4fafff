<!-- expect: mapForces=false on the mechanical output /root/copy/points -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <Node name="copy">
    <MechanicalObject name="points"/>
    <IdentityMapping mapForces="0"/>
  </Node>
</Node>
