<!-- expect: quad 0 of /root/surface uses point 4, which is out of range -->
<Node name="root" gravity="0 0 0">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology name="surface" quads="0 1 2 4"/>
  <QuadPressureForceField name="pressure" pressure="0 0 1" quadList="0"/>
</Node>
