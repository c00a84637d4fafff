<!-- expect: triangleList index 4 is out of range: /root/surface has 4 triangles -->
<Node name="root" gravity="0 0 0">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology name="surface" triangles="1 2 3  0 3 2  0 1 3  0 2 1"/>
  <TrianglePressureForceField name="pressure" pressure="0 0 1" triangleList="4"/>
</Node>
