<!-- expect: rotationMethod="hexahedron" (the frame of a hexahedron's averaged edges) applies to hexahedra, not prisms -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1  1 0 1  0 1 1" prisms="0 1 2 3 4 5"/>
  <MechanicalObject position="@mesh.position"/>
  <CorotationalFEMForceField template="Vec3,Prism" rotationMethod="hexahedron" youngModulus="1e5" poissonRatio="0.3"/>
</Node>
