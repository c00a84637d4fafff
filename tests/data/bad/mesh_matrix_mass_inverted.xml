<!-- expect: tetrahedron 0 is inverted or flat in the rest shape -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1" tetrahedra="0 2 1 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <MeshMatrixMass name="mass" massDensity="1000"/>
</Node>
