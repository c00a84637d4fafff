<!-- expect: no surface to press on: /root/surface has no triangles or quads -->
<Node name="root" gravity="0 0 0">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology name="surface" tetrahedra="0 1 2 3"/>
  <SurfacePressureForceField name="pressure" pressure="100"/>
</Node>
