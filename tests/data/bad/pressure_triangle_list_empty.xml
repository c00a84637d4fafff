<!-- expect: triangleList is empty: the load would do nothing -->
<Node name="root" gravity="0 0 0">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology name="surface" triangles="1 2 3  0 3 2  0 1 3  0 2 1"/>
  <TrianglePressureForceField name="pressure" pressure="0 0 1" triangleList=""/>
</Node>
