<!-- expect: /root/svd: the dense SVD is limited to 2000 unknowns; this system has 5184 -->
<!-- fails-at: run -->
<Node name="root" gravity="0 -9.81 0">
  <StaticSolver/>
  <SVDLinearSolver name="svd"/>
  <RegularGridTopology name="grid" n="12 12 12" min="0 0 0" max="1 1 1"/>
  <MechanicalObject name="dofs"/>
  <UniformMass totalMass="1"/>
  <HexahedronFEMForceField youngModulus="1e4" poissonRatio="0.3" method="small"/>
  <FixedProjectiveConstraint indices="0"/>
</Node>
