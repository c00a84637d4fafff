<!-- expect: triangleIndices index 4 is out of range: /root/surface has 4 triangles -->
<Node name="root" gravity="0 0 0">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology name="surface" triangles="1 2 3  0 3 2  0 1 3  0 2 1"/>
  <SurfacePressureForceField name="pressure" pressure="100" triangleIndices="0 1 2 4"/>
</Node>
