<?xml version="1.0"?>
<!-- A bar clamped at one end, sagging under its own weight: SOFA's way of
     making one (RegularGridTopology hexahedra, HexahedronFEMForceField,
     BoxROI + FixedProjectiveConstraint, EulerImplicitSolver).
       - a 0.1 x 0.1 x 1 m bar along z, 3 x 3 x 12 hexahedra;
       - corotated linear elasticity, method large (SOFA's default),
         E = 50 MPa, nu = 0.3 (a stiff polymer);
       - 10 kg in all (1000 kg/m^3), UniformMass;
       - the face z = 0 clamped; gravity along -y.
     Released at rest, it swings down and, damped by backward Euler and
     SOFA's usual Rayleigh terms, settles on its static sag: 2.3 cm at the
     tip (Euler-Bernoulli: 2.9 cm; so coarse a mesh of fully integrated
     hexahedra is stiffer in bending). tests/verification/
     test_hexahedron_cantilever.cpp checks it against the static solution.
     Run it with
       flexgraph run scenes/examples/hexahedron_bar.xml
     (200 steps of 10 ms: endTime below). -->
<Node name="root" dt="0.01" gravity="0 -9.81 0" endTime="2">
  <DefaultAnimationLoop/>
  <Node name="bar">
    <EulerImplicitSolver name="solver" rayleighStiffness="0.1" rayleighMass="0.1"/>
    <SparseLDLSolver name="linear"/>
    <RegularGridTopology name="grid" n="4 4 13" min="0 0 0" max="0.1 0.1 1"/>
    <MechanicalObject name="dofs"/>
    <UniformMass name="mass" totalMass="10"/>
    <HexahedronFEMForceField name="fem" method="large" youngModulus="5e7" poissonRatio="0.3"/>
    <BoxROI name="clamp" box="-0.01 -0.01 -0.001  0.11 0.11 0.001"/>
    <FixedProjectiveConstraint indices="@clamp.indices"/>
  </Node>
</Node>
