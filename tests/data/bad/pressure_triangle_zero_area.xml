<!-- expect: triangle 0 of /root/surface (nodes 0 1 1) has zero area at rest -->
<Node name="root" gravity="0 0 0">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology name="surface" triangles="0 1 1"/>
  <TrianglePressureForceField name="pressure" pressure="0 0 1" triangleList="0"/>
</Node>
