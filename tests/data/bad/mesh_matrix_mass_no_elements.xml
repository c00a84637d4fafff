<!-- expect: /root/mesh has no tetrahedra, hexahedra, triangles, quads or edges to weigh -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <MeshMatrixMass name="mass" massDensity="1000"/>
</Node>
