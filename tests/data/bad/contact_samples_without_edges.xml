<!-- expect: samplesPerEdge > 0 but the topology /root/MeshTopology has no edges -->
<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0.025" height="0.1"/>
  <MechanicalObject name="dofs" position="0 0 0.06  0 0 0.07"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology triangles=""/>
  <ObstacleContactForceField obstacles="@cylinder" contactRadius="1.55e-3" stiffness="1e4" samplesPerEdge="2"/>
</Node>
