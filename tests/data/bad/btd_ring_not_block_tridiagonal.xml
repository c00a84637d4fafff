<!-- expect: the system is not block tridiagonal: block 3 is coupled to block 1 -->
<!-- fails-at: run -->
<Node name="root" gravity="0 -9.81 0">
  <EulerImplicitSolver/>
  <BTDLinearSolver template="BTDMatrix6d"/>
  <MechanicalObject template="Rigid3d" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1  2 0 0 0 0 0 1  2 1 0 0 0 0 1"/>
  <MeshTopology lines="0 1 1 2 2 3 3 1"/>
  <FixedProjectiveConstraint indices="0"/>
  <UniformMass vertexMass="1 1 0.01 0 0 0 0.1 0 0 0 0.1"/>
  <BeamFEMForceField radius="0.1" youngModulus="2e7" poissonRatio="0.49"/>
</Node>
