<?xml version="1.0"?>
<!-- The paper's O-ring (Section III) as a 40-frame corotational beam ring,
     held (clamped) at its top frame, 30, and hanging under gravity: it sags, swings and,
     damped, settles. Run it with
       flexgraph run scenes/examples/hanging_ring.xml --steps 200
     Numbers from the paper: centre-line radius 26.05 mm (inner diameter 49 mm
     plus a 3.1 mm section), section radius 1.55 mm, E = 4.1 MPa, 40 nodes,
     dt = 10 ms. Chosen here (the paper gives none): Poisson's ratio 0.49
     (rubber is nearly incompressible; it only sets G for twist), density
     1150 kg/m^3 (nitrile rubber), Rayleigh damping 1 /s on the mass and
     0.005 s on the stiffness, so that the swing dies out in a few seconds. -->
<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <DefaultAnimationLoop/>
  <RingGenerator name="ring" center="0 0 0" axis="0 1 0" radius="0.02605" nbNodes="40"/>
  <Node name="oring">
    <EulerImplicitSolver name="solver" rayleighMass="1" rayleighStiffness="0.005"/>
    <CholmodSolver name="linear"/>
    <MechanicalObject name="frames" template="Rigid3d" position="@../ring.position"/>
    <MeshTopology name="topology" lines="@../ring.lines"/>
    <BeamFEMForceField name="beam" youngModulus="4.1e6" poissonRatio="0.49" radius="1.55e-3"/>
    <BeamMass name="mass" massDensity="1150"/>
    <FixedProjectiveConstraint name="grasp" indices="30"/>
    <VTKExporter filename="ring" edges="1" exportEveryNumberOfSteps="10" exportAtBegin="1"/>
  </Node>
</Node>
