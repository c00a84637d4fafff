<!-- expect: from a Vec3 state: /root/heat/u is Vec1d; set geometryState -->
<Node name="root" gravity="0 0 0">
  <MechanicalObject name="geometry" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <Node name="heat">
    <EulerImplicitSolver/>
    <SparseLDLSolver/>
    <MeshTopology name="mesh" tetrahedra="0 1 2 3"/>
    <MechanicalObject name="u" template="Vec1" position="0 0 0 1"/>
    <MeshMatrixMass template="Vec1,Vec3" massDensity="1"/>
  </Node>
</Node>
