<!-- expect: template Vec1d does not match the state /root/dofs (Vec3d) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass template="Vec1" vertexMass="1"/>
</Node>
