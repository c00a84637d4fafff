<?xml version="1.0"?>
<!-- The world of the paper's Section III (shared by oring_beam_success.xml and
     oring_beam_failure.xml, which add the hands' planned paths as the node
     "plan" with Trajectory components "left" and "right").

     From the paper: ring inner diameter 49 mm and cross-section 3.1 mm (so a
     centre-line radius of 26.05 mm and a section radius of 1.55 mm), cylinder
     diameter 50 mm, E = 4.1 MPa, 40 beam nodes, K = 3e10 N/m per axis,
     dt = 10 ms; the grasps are Dirichlet conditions (GraspConstraint), the
     hands force controlled, f = K (x - x_ref) (HandController).

     Chosen here, the paper gives none (each with its reason):
       poissonRatio 0.49    rubber is nearly incompressible; only sets G (twist)
       massDensity 1150     nitrile rubber, kg/m^3
       grasped nodes 10, 30 two opposite points (front and back, Fig. 2), so
                            that the left and right parts hang free: the left
                            is hooked on the cylinder first, the right follows
       angularStiffness 10  N m/rad: the hands hold orientation rigidly compared
                            with one beam element (EI/L ~ 5e-3 N m/rad)
       cylinder height 60 mm, top face at z = 0, axis along z
       contact stiffness    1e4 N/m per contact point (3 per element: the nodes
                            and 2 samples per edge), so that the ring's hoop
                            pressure (~0.1 N per node at 2 % stretch) sinks it
                            by ~10 um, under 1 % of its section
       friction 0.7         rubber on machined metal, dry (0.5 to 1); the paper
                            notes friction is not tuned either. Both outcomes
                            hold from 0.6 to 1 and from half to twice the
                            contact stiffness (tests/cli/test_paper_scenes.cpp);
                            at 0.5 the success path runs to the end but leaves
                            the ring on the top face
       rayleighMass 1 /s    the ring is hardly damped otherwise; this lets its
                            swing settle in about a second -->
<Node name="Group"> <!-- "Group": its children are inserted into the including node (SOFA's rule) -->
  <EulerImplicitSolver name="solver" rayleighMass="1" rayleighStiffness="0"/>
  <SparseLDLSolver name="linear"/>
  <!-- Newton iterations whose last one shrank the Newton decrement tenfold
       reuse that factorisation (chord steps): the same stopping test, about
       a third fewer assemblies and factorisations (docs/performance.md).
       A solve also ends when the Newton decrement g.H^-1 g still to come,
       estimated with a factor the last iteration validated, is below
       1e-11 J (the ring's elastic energy is ~1e-2 J): a third fewer
       iterations than polishing to round-off; the success margin moves by
       1.1e-7 m, the hand forces by at most 1.7e-4 N. -->
  <NewtonRaphsonSolver name="newton" reuseFactorization="0.1" newtonDecrementThreshold="1e-11"/>
  <HandForceLogger name="forces" filename="hand_forces.csv"/>

  <CylinderObstacle name="cylinder" center="0 0 -0.03" axis="0 0 1" radius="0.025" height="0.06"/>
  <ObstacleModel name="cylinderView" obstacle="@cylinder"/>
  <!-- Snapshots (flexgraph run --snapshots DIR): from the front, to the right and above, as in Fig. 3. -->
  <OffscreenCamera name="camera" position="0.085 -0.17 0.08" lookAt="0 0 -0.018" up="0 0 1" fieldOfView="32"
                   width="1280" height="720"/>
  <RingGenerator name="ringShape" center="-0.015 0 0.015" axis="0 0 1" radius="0.02605" nbNodes="40"/>

  <Node name="ring">
    <MechanicalObject name="frames" template="Rigid3d" position="@../ringShape.position"/>
    <MeshTopology name="centreLine" lines="@../ringShape.lines"/>
    <BeamFEMForceField name="beam" youngModulus="4.1e6" poissonRatio="0.49" radius="1.55e-3"/>
    <BeamMass name="mass" massDensity="1150"/>
    <ObstacleContactForceField name="contact" obstacles="@/cylinder" contactRadius="1.55e-3" stiffness="1e4"
                               samplesPerEdge="2" friction="0.7"/>
    <GraspConstraint name="leftGrasp" template="Rigid3d" indices="10" hand="@/leftHand/frame"/>
    <GraspConstraint name="rightGrasp" template="Rigid3d" indices="30" hand="@/rightHand/frame"/>
    <RingPlacementCriterion name="seated" cylinderCenter="@/cylinder.center" cylinderAxis="@/cylinder.axis"
                            cylinderHeight="@/cylinder.height" cylinderRadius="@/cylinder.radius"
                            crossSectionRadius="1.55e-3"/>
    <BeamTubeModel name="tube" radius="@beam.radius"/>
    <GraspPointsModel name="leftGrasped" indices="@leftGrasp.indices" active="@leftGrasp.active" radius="2e-3"/>
    <GraspPointsModel name="rightGrasped" indices="@rightGrasp.indices" active="@rightGrasp.active" radius="2e-3"/>
    <VTKExporter filename="ring" edges="1" exportEveryNumberOfSteps="10" exportAtBegin="1"/>
  </Node>

  <!-- Each hand starts at its grasped node, a frame with the world's axes
       (the grasp keeps the node's orientation relative to it). The ring starts
       flat, 15 mm above the top face, its centre 15 mm left of the axis. -->
  <Node name="leftHand">
    <MechanicalObject name="frame" template="Rigid3d" position="-0.015 0.02605 0.015  0 0 0 1"/>
    <HandController name="control" template="Rigid3d" label="left" trajectory="@/plan/left" stiffness="3e10"
                    angularStiffness="10"/>
    <HandModel name="gripper" size="0.008"/>
  </Node>
  <Node name="rightHand">
    <MechanicalObject name="frame" template="Rigid3d" position="-0.015 -0.02605 0.015  0 0 0 1"/>
    <HandController name="control" template="Rigid3d" label="right" trajectory="@/plan/right" stiffness="3e10"
                    angularStiffness="10"/>
    <HandModel name="gripper" size="0.008"/>
  </Node>
</Node>
