<!-- expect: a MeshMatrixMass on a Vec1 field takes the tetrahedra's volumes from a Vec3 state: none found from /root/mesh; set geometryState -->
<Node name="root" gravity="0 0 0">
  <MeshTopology name="mesh" tetrahedra="0 1 2 3"/>
  <Node name="heat">
    <EulerImplicitSolver/>
    <SparseLDLSolver/>
    <MechanicalObject name="u" template="Vec1" position="0 0 0 1"/>
    <MeshMatrixMass template="Vec1,Vec3" massDensity="1" topology="@../mesh"/>
  </Node>
</Node>
