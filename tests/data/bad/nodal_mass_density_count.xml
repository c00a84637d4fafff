<!-- expect: property has 2 values: give one, or one per point (6) -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1  1 0 1  0 1 1" prisms="0 1 2 3 4 5"/>
  <MechanicalObject position="@mesh.position"/>
  <NodalMassDensity property="1000 2000"/>
  <FEMMass template="Vec3,Prism"/>
</Node>
