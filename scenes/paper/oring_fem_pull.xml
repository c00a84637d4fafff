<?xml version="1.0"?>
<!-- The paper's Section IV ring as a tetrahedral FEM model: the TorusMeshGenerator's
     1088 nodes and 3072 tetrahedra (64 sections of a centre node plus 16
     nodes; ring centre-line radius 26.05 mm, section radius 1.55 mm), grasped
     at two opposite sections (0 and 32) by two hands that pull them 20 mm
     apart, solved in one static step from rest (the hands' references move
     from 0 to 10 mm outward each; StaticSolver solves for t = dt = 1 s).

     Material: Mooney-Rivlin with E = 6 (c1 + c2) = 4.1 MPa (the paper's E),
     c1 : c2 = 4 : 1 (a common rubber fit; the paper gives no constants), so
     c1 = 0.55 MPa, c2 = 0.133 MPa, mu = 2 (c1 + c2) = 1.37 MPa. The bulk
     modulus k0 = 100 mu (Poisson's ratio 0.495).
     Formulation: "mixed", the paper's element pressures (P1/P0 u/p,
     condensed per element). On these linear tetrahedra it locks in bending
     as the displacement form does: the pull force is 2.65 N, against 1.01 N
     with the locking-free formulation="nodalPressure" and 0.48 N for a
     128-node corotational beam of the same ring (E = 6 (c1 + c2), grasped at
     one centre-line node each side). The paper's mesh has one element
     through the section's radius, so even nodalPressure stays about 2x too
     stiff in bending. At k0 = 1000 mu the mixed form no longer converges in
     50 Newton iterations; nodalPressure converges in 34 (the energy and force
     of both formulations are regression values: tests/cli/test_fem_ring.cpp).
     Hands: K = 1e8 N/m (the ring's grasped sections follow them within 0.03 um),
     and 1e3 N m/rad on orientation.
     Run it (one step: endTime = dt = 1 s) with
       flexgraph run scenes/paper/oring_fem_pull.xml --output out/fem_pull -->
<Node name="root" gravity="0 0 0" dt="1" endTime="1">
  <DefaultAnimationLoop/>
  <StaticSolver name="solver"/>
  <CholmodSolver name="linear"/>
  <!-- Snapshots (flexgraph run --snapshots DIR): from above and in front. -->
  <OffscreenCamera name="camera" position="0 -0.11 0.075" lookAt="0 0 -0.002" up="0 0 1" fieldOfView="35"/>
  <TorusMeshGenerator name="torus" radius="0.02605" crossSectionRadius="0.00155" nbSlices="64" nbCircleNodes="16"/>
  <Node name="ring">
    <MeshTopology name="mesh" position="@../torus.position" tetrahedra="@../torus.tetrahedra"/>
    <MechanicalObject name="dofs" position="@../torus.position"/>
    <TetrahedronHyperelasticityFEMForceField name="fem" materialName="MooneyRivlin" formulation="mixed" ParameterSet="5.5e5 1.33e5 1.37e8"/>
    <GraspConstraint name="graspA" indices="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16" hand="@/handA/frame"/>
    <GraspConstraint name="graspB" indices="544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560" hand="@/handB/frame"/>
    <!-- The boundary surface coloured by each tetrahedron's strain energy density (J/m^3), averaged to the
         corners by volume. The pulled ring reaches about 1.2e5 J/m^3 at the grasped sections; the fixed range
         0 to 4e4 (higher values drawn yellow) shows the bending along the ring. docs/images/render_oring_fem_energy.png -->
    <OglModel name="surface" colorField="@fem.elementEnergyDensity" colorMap="viridis" colorRange="0 4e4"
              showColorBar="true" colorBarTitle="strain energy density" colorBarUnit="J/m³"/>
    <GraspPointsModel name="graspedA" indices="@graspA.indices" active="@graspA.active" radius="4e-4"/>
    <GraspPointsModel name="graspedB" indices="@graspB.indices" active="@graspB.active" radius="4e-4"/>
  </Node>
  <Node name="handA">
    <MechanicalObject name="frame" template="Rigid3d" position="0.02605 0 0 0 0 0 1"/>
    <Trajectory name="path" template="Rigid3d" times="0 1" positions="0.02605 0 0 0 0 0 1  0.03605 0 0 0 0 0 1"/>
    <HandController template="Rigid3d" stiffness="1e8" angularStiffness="1e3"/>
    <HandModel name="gripper" size="0.008" fingerAxis="1 0 0"/>
  </Node>
  <Node name="handB">
    <MechanicalObject name="frame" template="Rigid3d" position="-0.02605 0 0 0 0 0 1"/>
    <Trajectory name="path" template="Rigid3d" times="0 1" positions="-0.02605 0 0 0 0 0 1  -0.03605 0 0 0 0 0 1"/>
    <HandController template="Rigid3d" stiffness="1e8" angularStiffness="1e3"/>
    <HandModel name="gripper" size="0.008" fingerAxis="1 0 0"/>
  </Node>
</Node>
