#pragma once
// Scenes for the TrajectoryOptimizer tests.

#include <string>

namespace trajopt_test {

/// Three points on x (springs 0-1, 1-2 of rest length L = 0.05 m, stiffness K)
/// held at 0 and 2 by Vec3 hands on straight paths from a to b.
inline std::string chainScene(const std::string& planner, const std::string& pathA, const std::string& pathB) {
    return R"(<Node name="root" gravity="0 0 0" dt="1">
  <TrajectoryOptimizer name="planner" hands="@/handA/control @/handB/control" )" +
           planner + R"(/>
  <StaticSolver name="solver"/>
  <SparseLDLSolver name="linear"/>
  <Node name="object">
    <MechanicalObject name="dofs" position="0 0 0  0.05 0 0  0.1 0 0"/>
    <SpringForceField name="springs" stiffness="40" indices1="0 1" indices2="1 2" lengths="0.05"/>
    <GraspConstraint name="graspA" indices="0" hand="@/handA/frame"/>
    <GraspConstraint name="graspB" indices="2" hand="@/handB/frame"/>
  </Node>
  <Node name="handA">
    <MechanicalObject name="frame" position="0 0 0"/>
    <Trajectory name="path" times="0 1" positions=")" +
           pathA + R"("/>
    <HandController name="control" stiffness="1e5"/>
  </Node>
  <Node name="handB">
    <MechanicalObject name="frame" position="0.1 0 0"/>
    <Trajectory name="path" times="0 1" positions=")" +
           pathB + R"("/>
    <HandController name="control" stiffness="1e5"/>
  </Node>
</Node>)";
}

/// scenes/paper/oring_tetra_plan.xml (its world, oring_tetra_world.xml, without
/// the mass, friction and visuals, which do not change a plan) with a coarser
/// torus (slices x circle nodes) and the planner's attributes replaced by `planner`.
inline std::string ringScene(int slices, int circleNodes, const std::string& planner) {
    const int perSection = circleNodes + 1;
    std::string a, b;
    for (int i = 0; i < perSection; ++i) {
        a += std::to_string(i) + " ";
        b += std::to_string(slices / 2 * perSection + i) + " ";
    }
    return R"(<Node name="root" gravity="0 0 0" dt="1">
  <TrajectoryOptimizer name="planner" hands="@/handA/control @/handB/control" )" +
           planner + R"(/>
  <StaticSolver name="solver"/>
  <SparseLDLSolver name="linear"/>
  <CylinderObstacle name="cylinder" center="0 0 -0.03" axis="0 0 1" radius="0.025" height="0.06"/>
  <TorusMeshGenerator name="torus" center="0 0 0.004" radius="0.02605" crossSectionRadius="0.00155" nbSlices=")" +
           std::to_string(slices) + R"(" nbCircleNodes=")" + std::to_string(circleNodes) + R"("/>
  <Node name="ring">
    <MeshTopology name="mesh" position="@../torus.position" tetrahedra="@../torus.tetrahedra"/>
    <MechanicalObject name="dofs" position="@../torus.position"/>
    <TetrahedronHyperelasticityFEMForceField name="fem" materialName="MooneyRivlin" ParameterSet="5.5e5 1.33e5 1.37e8"
        formulation="mixed"/>
    <ObstacleContactForceField name="contact" obstacles="@/cylinder" contactRadius="1e-6" stiffness="1e5"/>
    <GraspConstraint name="graspA" indices=")" +
           a + R"(" hand="@/handA/frame"/>
    <GraspConstraint name="graspB" indices=")" +
           b + R"(" hand="@/handB/frame"/>
    <RingPlacementCriterion name="seated" cylinderCenter="@/cylinder.center" cylinderAxis="@/cylinder.axis"
        cylinderHeight="@/cylinder.height" cylinderRadius="@/cylinder.radius" crossSectionRadius="1.55e-3"/>
  </Node>
  <Node name="handA">
    <MechanicalObject name="frame" template="Rigid3d" position="0.02605 0 0.004 0 0 0 1"/>
    <Trajectory name="path" template="Rigid3d" times="0 1" positions="0.02605 0 0.004 0 0 0 1  0.0285 0 -0.015 0 0 0 1"/>
    <HandController name="control" template="Rigid3d" stiffness="1e8" angularStiffness="1e3"/>
  </Node>
  <Node name="handB">
    <MechanicalObject name="frame" template="Rigid3d" position="-0.02605 0 0.004 0 0 0 1"/>
    <Trajectory name="path" template="Rigid3d" times="0 1" positions="-0.02605 0 0.004 0 0 0 1  -0.0285 0 -0.015 0 0 0 1"/>
    <HandController name="control" template="Rigid3d" stiffness="1e8" angularStiffness="1e3"/>
  </Node>
</Node>)";
}

} // namespace trajopt_test
