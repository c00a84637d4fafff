<?xml version="1.0"?>
<!-- Two rubber rings dropped onto a soft slab: deformable bodies in contact
     with each other, through SOFA's collision pipeline (docs/contact.md,
     "Surface contact").
       - the slab: 24 x 24 x 3 cm, a grid of 8 x 8 x 1 hexahedra split into
         tetrahedra, neo-Hookean (E ~ 0.3 MPa), clamped along two sides;
       - the rings: tori of tetrahedra (TorusMeshGenerator, centre-line radius
         4 cm, tube radius 7 mm, 32 x 8), neo-Hookean rubber (E ~ 0.9 MPa),
         1100 kg/m^3. The lower one falls flat, the upper one tilted, 3 cm
         above it, and lands across it;
       - contact: the boundary triangles of all three bodies
         (TriangleCollisionModel), the log-penalty within 1.5 mm, Coulomb
         friction mu = 0.5, CCD on every Newton step. One ODE solver animates
         the three bodies, so contact couples them implicitly.
     Run it with
       flexgraph run scenes/examples/rings_on_slab.xml --snapshots out/frames --every 10
     and assemble the film strip of docs/contact.md with tools/film-strip.py. -->
<Node name="root" dt="0.01" gravity="0 0 -9.81" endTime="0.8">
  <DefaultAnimationLoop/>
  <OffscreenCamera name="camera" position="0.13 -0.17 0.09" lookAt="0 0 0.012" up="0 0 1" fieldOfView="35"
                   width="960" height="540"/>
  <CollisionPipeline name="pipeline"/>
  <BruteForceBroadPhase/>
  <BVHNarrowPhase/>
  <MinProximityIntersection alarmDistance="0.003" contactDistance="0.0015"/>
  <CollisionResponse response="PenalityContactForceField" responseParams="mu=0.5"/>
  <EulerImplicitSolver name="solver" rayleighMass="0.5"/>
  <SparseLDLSolver name="linear"/>
  <Node name="slab">
    <RegularGridTopology name="grid" n="9 9 2" min="-0.12 -0.12 -0.03" max="0.12 0.12 0"/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position"/>
    <MeshMatrixMass massDensity="1000" topology="@tets"/>
    <!-- [mu K] (Pa) -->
    <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet="1e5 1e6" topology="@tets"/>
    <BoxROI name="sides" box="-0.121 -0.121 -0.031 -0.119 0.121 0.001  0.119 -0.121 -0.031 0.121 0.121 0.001"
            topology="@tets"/>
    <FixedProjectiveConstraint indices="@sides.indices"/>
    <TriangleCollisionModel topology="@tets" contactStiffness="40"/>
    <Node name="visual">
      <TriangleSetTopologyContainer name="boundary"/>
      <Tetra2TriangleTopologicalMapping input="@../tets" output="@boundary"/>
      <OglModel name="surface" src="@boundary" color="0.55 0.62 0.7 1"/>
      <IdentityMapping input="@../dofs" output="@surface"/>
    </Node>
  </Node>
  <Node name="lower">
    <TorusMeshGenerator name="mesh" center="0 0 0.0085" axis="0 0 1" radius="0.04" crossSectionRadius="0.007"
                        nbSlices="32" nbCircleNodes="8"/>
    <MeshTopology name="tets" position="@mesh.position" tetrahedra="@mesh.tetrahedra"/>
    <MechanicalObject name="dofs" position="@mesh.position"/>
    <MeshMatrixMass massDensity="1100" topology="@tets"/>
    <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet="3e5 3e6" topology="@tets"/>
    <TriangleCollisionModel topology="@tets" contactStiffness="40"/>
    <Node name="visual">
      <TriangleSetTopologyContainer name="boundary"/>
      <Tetra2TriangleTopologicalMapping input="@../tets" output="@boundary"/>
      <OglModel name="surface" src="@boundary" color="0.85 0.35 0.25 1"/>
      <IdentityMapping input="@../dofs" output="@surface"/>
    </Node>
  </Node>
  <Node name="upper">
    <TorusMeshGenerator name="mesh" center="0.015 0 0.05" axis="0.4 0 1" radius="0.04" crossSectionRadius="0.007"
                        nbSlices="32" nbCircleNodes="8"/>
    <MeshTopology name="tets" position="@mesh.position" tetrahedra="@mesh.tetrahedra"/>
    <MechanicalObject name="dofs" position="@mesh.position"/>
    <MeshMatrixMass massDensity="1100" topology="@tets"/>
    <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet="3e5 3e6" topology="@tets"/>
    <TriangleCollisionModel topology="@tets" contactStiffness="40"/>
    <Node name="visual">
      <TriangleSetTopologyContainer name="boundary"/>
      <Tetra2TriangleTopologicalMapping input="@../tets" output="@boundary"/>
      <OglModel name="surface" src="@boundary" color="0.95 0.75 0.25 1"/>
      <IdentityMapping input="@../dofs" output="@surface"/>
    </Node>
  </Node>
</Node>
