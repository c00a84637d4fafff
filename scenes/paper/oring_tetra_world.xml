<?xml version="1.0"?>
<!-- The world of the paper's Section IV (shared by oring_tetra_plan.xml, which
     plans the hands' path, and oring_tetra_replay.xml, which replays a plan
     in dynamics). The including scene supplies the solvers, dt and gravity.

     The cylinder of oring_beam_world.xml (centre 0 0 -0.03, radius 25 mm,
     height 60 mm, top face at z = 0, axis along z) and the tetrahedral ring
     (TorusMeshGenerator: 1088 nodes, 3072 tetrahedra, 64 sections of a centre
     node and 16 surface nodes; centre-line radius 26.05 mm, section radius
     1.55 mm), flat and centred 4 mm above the top face. Two hands grasp
     sections 0 and 32 (+x and -x); their keyframes are the straight path from
     the start to the goal, around the cylinder 15 mm below its top face and
     2.45 mm further out, so that the ring is stretched to pass the cylinder.
     That straight path drives the ring's +-y parts through the cylinder's top
     (the ring's inner radius, 24.5 mm, is below the cylinder's): the planner
     (oring_tetra_plan.xml) pulls them out.

     Chosen here (the paper gives none):
       material         that of oring_fem_pull.xml (Mooney-Rivlin c1 = 0.55 MPa,
                        c2 = 0.133 MPa, k0 = 100 mu: Poisson's ratio 0.495; the
                        `mixed` u/p formulation, pressures condensed per element)
       massDensity 1150 nitrile rubber, kg/m^3 (as the beam ring): 1.4 g in all.
                        MeshMatrixMass, consistent. In the plan (gravity 0) it
                        adds nothing
       contact          stiffness 1e5 N/m per node, contact radius 1 um (the nodes
                        are the contact points; the reported penetration is the
                        overlap). The replay's outcome depends on it too: planned
                        and replayed at 5e4 the plan still seats the ring and the
                        straight path fails; at 2e5 both seat it; this plan (made
                        at 1e5) replayed at 5e4 fails
       friction 0.3     lubricated rubber on steel (O-rings are greased for
                        assembly; dry, the beam scenes' 0.7). It acts in dynamics
                        only: the planner does not see it. The outcome depends on
                        it (measured with the replay scene, dt = 10 ms): the
                        plan's replay seats the ring up to mu = 0.35 and leaves
                        the ring's +-y parts stuck on the top face from 0.4; the
                        straight path seats it up to 0.25 and fails from 0.3.
                        0.3 is in that window. Without friction the released ring
                        slides down the cylinder and off it under gravity: its hoop
                        tension presses it on the side, nothing holds it axially
       hands            K = 1e8 N/m and 1e3 N m/rad: the grasped sections follow
                        the hands within 0.03 um (oring_fem_pull.xml); in
                        dynamics the hand frames carry only the grasped nodes'
                        mass (~22 mg, one of 64 sections), so the hand-ring mode is
                        at ~3e5 Hz, omega dt ~ 2e4: backward Euler damps it, and the
                        sections follow the hands within f / K ~ 0.2 um at the
                        peak hand force (~20 N)
       interpolation    cubic (C1, zero velocity at the ends): the replayed hands
                        pass through the plan's samples without velocity jumps
       grasps           close at t = 0, open at t = 1.2 s, 0.2 s after the plan's
                        end (t = 1 s), so that the replay checks that the ring
                        stays seated on its own -->
<Node name="Group"> <!-- "Group": its children are inserted into the including node (SOFA's rule) -->
  <CylinderObstacle name="cylinder" center="0 0 -0.03" axis="0 0 1" radius="0.025" height="0.06"/>
  <ObstacleModel name="cylinderView" obstacle="@cylinder"/>
  <!-- Snapshots (flexgraph run --snapshots DIR): from the front, to the right and above, as for the beam. -->
  <OffscreenCamera name="camera" position="0.085 -0.17 0.08" lookAt="0 0 -0.016" up="0 0 1" fieldOfView="30"
                   width="1280" height="720"/>
  <TorusMeshGenerator name="torus" center="0 0 0.004" radius="0.02605" crossSectionRadius="0.00155" nbSlices="64"
                      nbCircleNodes="16"/>
  <Node name="ring">
    <MeshTopology name="mesh" position="@../torus.position" tetrahedra="@../torus.tetrahedra"/>
    <MechanicalObject name="dofs" position="@../torus.position"/>
    <TetrahedronHyperelasticityFEMForceField name="fem" materialName="MooneyRivlin" ParameterSet="5.5e5 1.33e5 1.37e8"
                                             formulation="mixed"/>
    <MeshMatrixMass name="mass" massDensity="1150"/>
    <!-- samplesPerTriangle: 0 (the nodes touch); oring_tetra_surface_*.xml set 3 -->
    <ObstacleContactForceField name="contact" obstacles="@/cylinder" contactRadius="1e-6" stiffness="1e5"
                               friction="0.3" samplesPerTriangle="0"/>
    <GraspConstraint name="graspA" indices="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16" hand="@/handA/frame"
                     releaseTime="1.2"/>
    <GraspConstraint name="graspB" indices="544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560"
                     hand="@/handB/frame" releaseTime="1.2"/>
    <RingPlacementCriterion name="seated" cylinderCenter="@/cylinder.center" cylinderAxis="@/cylinder.axis"
                            cylinderHeight="@/cylinder.height" cylinderRadius="@/cylinder.radius"
                            crossSectionRadius="1.55e-3"/>
    <OglModel name="surface" color="0.2 0.45 0.85"/>
    <GraspPointsModel name="graspedA" indices="@graspA.indices" active="@graspA.active" radius="4e-4"/>
    <GraspPointsModel name="graspedB" indices="@graspB.indices" active="@graspB.active" radius="4e-4"/>
  </Node>
  <Node name="handA">
    <MechanicalObject name="frame" template="Rigid3d" position="0.02605 0 0.004 0 0 0 1"/>
    <Trajectory name="path" template="Rigid3d" interpolation="cubic" times="0 1"
                positions="0.02605 0 0.004 0 0 0 1  0.0285 0 -0.015 0 0 0 1"/>
    <HandController name="control" template="Rigid3d" stiffness="1e8" angularStiffness="1e3"/>
    <HandModel name="gripper" size="0.008" fingerAxis="1 0 0"/>
  </Node>
  <Node name="handB">
    <MechanicalObject name="frame" template="Rigid3d" position="-0.02605 0 0.004 0 0 0 1"/>
    <Trajectory name="path" template="Rigid3d" interpolation="cubic" times="0 1"
                positions="-0.02605 0 0.004 0 0 0 1  -0.0285 0 -0.015 0 0 0 1"/>
    <HandController name="control" template="Rigid3d" stiffness="1e8" angularStiffness="1e3"/>
    <HandModel name="gripper" size="0.008" fingerAxis="1 0 0"/>
  </Node>
</Node>
