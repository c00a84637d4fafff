<!-- expect: give exactly one of massDensity and totalMass -->
<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1" tetrahedra="0 1 2 3"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <MeshMatrixMass name="mass" massDensity="1000" totalMass="1"/>
</Node>
