<?xml version="1.0"?>
<!-- A square cloth, 1 m x 1 m, held at two corners and released flat under
     gravity: it falls and drapes, swinging about the line between its
     corners, and settles (Rayleigh mass damping 1 /s). The cloth is SOFA's:
     a corotated plane-stress membrane (TriangularFEMForceField, E h = 60 N/m,
     nu = 0.3) with springs across every inner edge (TriangularBendingSprings,
     300 N/m), on the triangles of a 21 x 21 grid, 0.1 kg/m^2.
       flexgraph run scenes/examples/cloth.xml --snapshots out/frames -->
<Node name="root" dt="0.01" gravity="0 0 -9.81" endTime="2">
  <DefaultAnimationLoop/>
  <Node name="cloth">
    <EulerImplicitSolver name="solver" rayleighMass="1"/>
    <CholmodSolver name="linear"/>
    <RegularGridTopology name="grid" n="21 21 1" min="0 0 0" max="1 1 0"/>
    <MechanicalObject name="dofs"/>
    <DiagonalMass name="mass" massDensity="0.1"/>
    <TriangularFEMForceField name="membrane" youngModulus="60" poissonRatio="0.3" method="large"/>
    <TriangularBendingSprings name="bending" stiffness="300" damping="1"/>
    <!-- the corners (0, 0) and (1, 0) -->
    <FixedProjectiveConstraint name="pins" indices="0 20"/>
    <Node name="visual">
      <OglModel name="surface" src="@../grid" color="0.85 0.35 0.25 1"/>
      <IdentityMapping input="@../dofs" output="@surface"/>
    </Node>
  </Node>
</Node>
