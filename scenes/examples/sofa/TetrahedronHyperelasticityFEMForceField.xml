<?xml version="1.0"?>
<!-- The structure of SOFA's example scene
     examples/Component/SolidMechanics/FEM/TetrahedronHyperelasticityFEMForceField.scn,
     rewritten for flexgraph: beams of 1 x 1 x 2.7 m, each a RegularGridTopology
     of 3 x 3 x 8 nodes whose hexahedra a Hexa2TetraTopologicalMapping splits into
     tetrahedra in a child node, clamped at z = 0 and bending under gravity, one
     beam per hyperelastic material.

     Left out of SOFA's scene:
       - the collision pipeline (CollisionPipeline, BruteForceBroadPhase,
         BVHNarrowPhase, CollisionResponse, MinProximityIntersection): the beams
         are apart and never touch, and each has its own ODE solver, which
         flexgraph's contact does not couple yet (docs/contact.md);
     and, because flexgraph does not have them (each gives a clear "unknown
     tag" or "unknown material" error):
       - the "Corrotational" beam (TetrahedronFEMForceField, linear corotational);
       - the "ArrudaBoyce" beam (SOFA's default material; flexgraph asks for materialName);
       - Visual3DText labels.
     UniformMass writes SOFA's default vertexMass="1" (kg), which flexgraph asks
     to be explicit. -->
<Node name="root" dt="0.005" showBoundingTree="0" gravity="0 -9 0">
  <RequiredPlugin name="Sofa.Component.Constraint.Projective"/>
  <RequiredPlugin name="Sofa.Component.Engine.Select"/>
  <RequiredPlugin name="Sofa.Component.LinearSolver.Iterative"/>
  <RequiredPlugin name="Sofa.Component.Mass"/>
  <RequiredPlugin name="Sofa.Component.ODESolver.Backward"/>
  <RequiredPlugin name="Sofa.Component.SolidMechanics.FEM.HyperElastic"/>
  <RequiredPlugin name="Sofa.Component.StateContainer"/>
  <RequiredPlugin name="Sofa.Component.Topology.Container.Dynamic"/>
  <RequiredPlugin name="Sofa.Component.Topology.Container.Grid"/>
  <RequiredPlugin name="Sofa.Component.Topology.Mapping"/>
  <VisualStyle displayFlags="showForceFields showBehaviorModels"/>
  <DefaultAnimationLoop/>

  <Node name="StVenantKirchhoff">
    <EulerImplicitSolver name="cg_odesolver" printLog="false"/>
    <CGLinearSolver name="linear solver" iterations="25" tolerance="1.0e-9" threshold="1.0e-9"/>
    <RegularGridTopology name="hexaGrid" min="0 0 0" max="1 1 2.7" n="3 3 8" p0="0 0 0"/>
    <MechanicalObject name="mechObj"/>
    <UniformMass vertexMass="1"/>
    <Node name="tetras">
      <TetrahedronSetTopologyContainer name="Container"/>
      <TetrahedronSetTopologyModifier name="Modifier"/>
      <TetrahedronSetGeometryAlgorithms name="GeomAlgo" template="Vec3"/>
      <Hexa2TetraTopologicalMapping name="default28" input="@../" output="@Container" printLog="0"/>
      <!-- [mu lambda] (Pa) -->
      <TetrahedronHyperelasticityFEMForceField name="FEM" materialName="StVenantKirchhoff"
                                               ParameterSet="3448.2759 31034.483"/>
    </Node>
    <BoxROI name="box" box="0 0 0 1 1 0.05" drawBoxes="1"/>
    <FixedProjectiveConstraint indices="@box.indices"/>
  </Node>

  <Node name="NeoHookean">
    <EulerImplicitSolver name="cg_odesolver" printLog="false"/>
    <CGLinearSolver name="linear solver" iterations="25" tolerance="1.0e-9" threshold="1.0e-9"/>
    <RegularGridTopology name="hexaGrid" min="0 0 0" max="1 1 2.7" n="3 3 8" p0="2 0 0"/>
    <MechanicalObject name="mechObj"/>
    <UniformMass vertexMass="1"/>
    <Node name="tetras">
      <TetrahedronSetTopologyContainer name="Container"/>
      <TetrahedronSetTopologyModifier name="Modifier"/>
      <TetrahedronSetGeometryAlgorithms name="GeomAlgo" template="Vec3"/>
      <Hexa2TetraTopologicalMapping name="default28" input="@../" output="@Container" printLog="0"/>
      <!-- [mu k] (Pa) -->
      <TetrahedronHyperelasticityFEMForceField name="FEM" materialName="NeoHookean"
                                               ParameterSet="3448.2759 31034.483"/>
    </Node>
    <BoxROI name="box" box="2 0 0 3 1 0.05" drawBoxes="1"/>
    <FixedProjectiveConstraint indices="@box.indices"/>
  </Node>

  <Node name="MooneyRivlin">
    <EulerImplicitSolver name="cg_odesolver" printLog="false"/>
    <CGLinearSolver name="linear solver" iterations="25" tolerance="1.0e-9" threshold="1.0e-9"/>
    <RegularGridTopology name="hexaGrid" min="0 0 0" max="1 1 2.7" n="3 3 8" p0="4 0 0"/>
    <MechanicalObject name="mechObj"/>
    <UniformMass vertexMass="1"/>
    <Node name="tetras">
      <TetrahedronSetTopologyContainer name="Container"/>
      <TetrahedronSetTopologyModifier name="Modifier"/>
      <TetrahedronSetGeometryAlgorithms name="GeomAlgo" template="Vec3"/>
      <Hexa2TetraTopologicalMapping name="default28" input="@../" output="@Container" printLog="0"/>
      <!-- [C01 C10 k0] (Pa) -->
      <TetrahedronHyperelasticityFEMForceField name="FEM" materialName="MooneyRivlin" ParameterSet="5000 7000 10"/>
    </Node>
    <BoxROI name="box" box="4 0 0 5 1 0.05" drawBoxes="1"/>
    <FixedProjectiveConstraint indices="@box.indices"/>
  </Node>
</Node>
