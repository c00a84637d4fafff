<!-- expect: acts on /root/surface/points, a state mapped by /root/surface/map, where a fixed point is a combination of DOFs (only Identity, Subset and SubsetMultiMapping copy one); put the constraint on the state the mapping reads (/root/dofs) -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <MeshTopology tetrahedra="0 1 2 3"/>
  <UniformMass vertexMass="1"/>
  <Node name="surface">
    <MechanicalObject name="points" position="0.2 0.2 0.2"/>
    <BarycentricMapping name="map"/>
    <FixedProjectiveConstraint indices="0"/>
  </Node>
</Node>
