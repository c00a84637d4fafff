<!-- expect: no nodal mass density found -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1  1 0 1  0 1 1" prisms="0 1 2 3 4 5"/>
  <MechanicalObject position="@mesh.position"/>
  <FEMMass template="Vec3,Prism"/>
</Node>
