#pragma once
// Scenes shared by the Lagrangian route's tests (test_lagrangian_contact,
// _models, _unbuilt).

#include <string>

namespace flexgraph::test {

/// A 10 cm, 1 kg stiff cube of 8 nodes (125 g each, E = 1e7 Pa) in node
/// `block`, 1 mm above z = 0, its points a PointCollisionModel, with the
/// constraint correction `correction`.
inline std::string deformableBlock(const std::string& correction) {
    return R"(
  <Node name="block">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <RegularGridTopology name="grid" n="2 2 2" min="-0.05 -0.05 0.001" max="0.05 0.05 0.101"/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position"/>
    <UniformMass vertexMass="0.125"/>
    <TetrahedronFEMForceField youngModulus="1e7" poissonRatio="0.3" topology="@tets"/>
    <PointCollisionModel/>
    )" + correction +
           R"(
  </Node>)";
}

/// A soft 10 cm cube (8 nodes of 125 g, E = 1e5 Pa, nu = 0.3) in node
/// `cube`, hung by its corner 7 from a fixed point at (0.05, 0.05, 0.1) by
/// BilateralLagrangianConstraint under FreeMotionAnimationLoop; `solver` is
/// the constraint solver's element, `correction` the cube's correction.
inline std::string hangingCubeScene(const std::string& solver,
                                    const std::string& correction = "<LinearSolverConstraintCorrection/>",
                                    const std::string& cube = "cube") {
    return R"(<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <FreeMotionAnimationLoop/> )" +
           solver + R"(
  <Node name="anchor"> <MechanicalObject name="point" position="0.05 0.05 0.1"/> </Node>
  <Node name=")" +
           cube +
           R"(">
    <EulerImplicitSolver rayleighMass="1"/> <SparseLDLSolver/>
    <RegularGridTopology name="grid" n="2 2 2" min="-0.05 -0.05 0" max="0.05 0.05 0.1"/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position"/>
    <UniformMass vertexMass="0.125"/>
    <TetrahedronFEMForceField youngModulus="1e5" poissonRatio="0.3" topology="@tets"/>
    )" + correction +
           R"(
  </Node>
  <BilateralLagrangianConstraint template="Vec3" object1="@anchor/point" object2="@)" +
           cube + R"(/dofs"
                                 first_point="0" second_point="7"/>
</Node>)";
}

} // namespace flexgraph::test
