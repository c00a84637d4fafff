// SOFA's UniformLagrangianConstraint and PrecomputedConstraintCorrection
// (components/lagrangian) against analytic references and the exact correction:
//   uniform      a point hung on a massless rod: the rod's elongation (a
//                DistanceMapping's Vec1 output) held at 0 by the constraint.
//                At rest the multiplier is the weight, -m g, exactly; swung
//                by 0.1 rad the rod keeps its length to the solver's
//                tolerance, the period is 2 pi sqrt(L/g) (1 + theta0^2 / 16)
//                and the tension at the bottom m g (3 - 2 cos theta0); both
//                solve levels and both block layouts (iterative) agree;
//                constrainToRestPos holds a Vec3 body at its rest positions
//                with multipliers m g on every point; SOFA's inextensible
//                wire of 20 particles keeps its segments to the step's
//                linearisation error: 3e-7 m at dt = 1 ms, a segment's
//                length at SOFA's 10 ms when its end whips;
//   precomputed  on a linear elastic cube (small strain) pulled by an
//                attachment, the precomputed rest compliance moves it as the
//                exact correction does, to round-off; on a corotational
//                cube swinging through a large rotation the two differ
//                (measured: after 1 s the exact one hangs, the precomputed
//                one has turned 9 of the 55 degrees); rotations,
//                fileCompliance, fileDir and a dense compliance above 512
//                MiB are located errors.

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "framework/core/BaseData.h"
#include "framework/core/Data.h"
#include "framework/core/Error.h"
#include "framework/mechanics/MechanicalState.h"

#include "support/LagrangianScenes.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double g = 9.81;

/// The multipliers the scene's solver exported (computeConstraintForces).
std::vector<double> constraintForces(Simulation& sim) {
    BaseData* field = test::findByPath(sim.root(), "/root/solver")->findField("constraintForces");
    return dynamic_cast<Data<std::vector<double>>&>(*field).value();
}

/// A point of mass m on a rod of length L from a fixed pivot at the origin,
/// starting at angle theta0 from the vertical (-y), at rest.
std::string pendulum(double theta0, const std::string& loop = "<FreeMotionAnimationLoop/>",
                     const std::string& iterative = "true", double dt = 0.001) {
    char bobAt[64];
    std::snprintf(bobAt, sizeof bobAt, "%.17g %.17g 0", std::sin(theta0), -std::cos(theta0));
    return R"(<Node name="root" dt=")" + std::to_string(dt) + R"(" gravity="0 -9.81 0">
  )" + loop +
           R"(
  <BlockGaussSeidelConstraintSolver name="solver" maxIterations="1000" tolerance="1e-15" computeConstraintForces="1"/>
  <EulerImplicitSolver/> <SparseLDLSolver/> <GenericConstraintCorrection/>
  <MechanicalObject name="dofs" position="0 0 0  )" +
           bobAt + R"("/>
  <EdgeSetTopologyContainer edges="0 1"/>
  <FixedProjectiveConstraint indices="0"/>
  <UniformMass vertexMass="0.5"/>
  <Node name="rod">
    <MechanicalObject template="Vec1" name="elongation"/>
    <DistanceMapping/>
    <UniformLagrangianConstraint template="Vec1" iterative=")" +
           iterative + R"("/>
  </Node>
</Node>)";
}

Vec3 bob(Simulation& sim) {
    return test::componentAt<MechanicalState>(sim, "/root/dofs").centers()[1];
}

TEST(UniformLagrangianConstraint, HoldsAHangingPointWithItsWeight) {
    auto sim = test::makeSimulation(pendulum(0));
    double worst = 0;
    for (int s = 0; s < 100; ++s) {
        sim->step();
        worst = std::max(worst, (bob(*sim) - Vec3(0, -1, 0)).norm());
    }
    const double lambda = constraintForces(*sim).at(0);
    std::printf("hanging point: multiplier %.12f N (weight -m g = %.12f N), largest motion %.2e m\n", lambda, -0.5 * g,
                worst);
    EXPECT_NEAR(lambda, -0.5 * g, 1e-9);
    EXPECT_LT(worst, 1e-12);
}

struct Swing {
    double period = 0;        ///< from the first two downward crossings of x = 0 (s)
    double bottomTension = 0; ///< -lambda at the first crossing (N)
    double worstLength = 0;   ///< largest |l - 1| (m)
    std::vector<Vec3> end;
};

Swing swing(const std::string& xml, int steps) {
    auto sim = test::makeSimulation(xml);
    Swing out;
    double previous = bob(*sim).x(), firstCrossing = -1;
    for (int s = 1; s <= steps; ++s) {
        sim->step();
        const Vec3 p = bob(*sim);
        out.worstLength = std::max(out.worstLength, std::abs(p.norm() - 1));
        if (previous > 0 && p.x() <= 0) { // passing the bottom leftwards
            const double t = (s - 1 + previous / (previous - p.x())) * sim->dt();
            if (firstCrossing < 0) {
                firstCrossing = t;
                out.bottomTension = -constraintForces(*sim).at(0);
            } else if (out.period == 0) {
                out.period = t - firstCrossing;
            }
        }
        previous = p.x();
    }
    out.end = test::componentAt<MechanicalState>(*sim, "/root/dofs").centers();
    return out;
}

TEST(UniformLagrangianConstraint, KeepsASwingingRodItsLength) {
    const double theta0 = 0.1, mass = 0.5;
    const Swing s = swing(pendulum(theta0), 3000);
    const double period = 2 * std::numbers::pi * std::sqrt(1 / g) * (1 + theta0 * theta0 / 16);
    const double tension = mass * g * (3 - 2 * std::cos(theta0));
    std::printf("pendulum: period %.5f s (analytic %.5f), tension at the bottom %.6f N (analytic %.6f), largest "
                "length error %.2e m\n",
                s.period, period, s.bottomTension, tension, s.worstLength);
    EXPECT_LT(s.worstLength, 1e-9);
    EXPECT_NEAR(s.period, period, 1e-3 * period);
    // Backward Euler's damping takes a little of the swing's energy by the bottom.
    EXPECT_NEAR(s.bottomTension, tension, 1e-3 * tension);
}

TEST(UniformLagrangianConstraint, LevelsAndBlockLayoutsAgree) {
    const Swing reference = swing(pendulum(0.1), 600);
    const Swing oneBlock = swing(pendulum(0.1, "<FreeMotionAnimationLoop/>", "false"), 600);
    const Swing velocity = swing(pendulum(0.1, R"(<FreeMotionAnimationLoop solveVelocityConstraintFirst="1"/>)"), 600);
    const double blocks = (reference.end[1] - oneBlock.end[1]).norm();
    const double levels = (reference.end[1] - velocity.end[1]).norm();
    std::printf("pendulum after 0.6 s: iterative against one block %.2e m, position against velocity level "
                "%.2e m (velocity level's largest length error %.2e m)\n",
                blocks, levels, velocity.worstLength);
    EXPECT_LT(blocks, 1e-12);
    EXPECT_LT(levels, 1e-10);
    EXPECT_LT(velocity.worstLength, 1e-9);
}

TEST(UniformLagrangianConstraint, HoldsABodyAtItsRestPositions) {
    auto sim = test::makeSimulation(R"(<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <FreeMotionAnimationLoop/>
  <BlockGaussSeidelConstraintSolver name="solver" tolerance="1e-15" computeConstraintForces="1"/>
  <EulerImplicitSolver/> <SparseLDLSolver/> <LinearSolverConstraintCorrection/>
  <MechanicalObject name="dofs" position="0 0 1  1 0 1" rest_position="0 0 1.5  1 0 1.5"/>
  <UniformMass vertexMass="2"/>
  <UniformLagrangianConstraint template="Vec3" constrainToRestPos="1"/>
</Node>)");
    for (int s = 0; s < 10; ++s)
        sim->step();
    const std::vector<Vec3> x = test::componentAt<MechanicalState>(*sim, "/root/dofs").centers();
    const std::vector<double> lambda = constraintForces(*sim);
    std::printf("held body: points at z = %.15f, %.15f m; z multipliers %.12f, %.12f N (m g = %.12f N)\n", x[0].z(),
                x[1].z(), lambda.at(2), lambda.at(5), 2 * g);
    EXPECT_NEAR(x[0].z(), 1.5, 1e-12); // moved to the rest positions at the first step
    EXPECT_NEAR(x[1].x(), 1.0, 1e-12);
    EXPECT_NEAR(lambda.at(2), 2 * g, 1e-9);
    EXPECT_NEAR(lambda.at(5), 2 * g, 1e-9);
    EXPECT_NEAR(lambda.at(0), 0, 1e-9);
}

/// SOFA's InextensiblePendulum.scn without its display parts (TransformEngine's
/// translation, the trail): a 1 m, 1 g wire of 20 particles, fixed at one
/// end, its 19 elongations held at 0 as one block, at the velocity level.
std::string inextensibleWire(const std::string& dt) {
    return R"(<Node name="root" gravity="0 -10 0" dt=")" + dt + R"(">
  <FreeMotionAnimationLoop solveVelocityConstraintFirst="true"/>
  <BlockGaussSeidelConstraintSolver name="solver" tolerance="1e-9" maxIterations="1000"/>
  <StringMeshCreator name="loader" resolution="20" scale3d="1 1 1"/>
  <EulerImplicitSolver/> <EigenSimplicialLLT template="CompressedRowSparseMatrixMat3x3"/> <GenericConstraintCorrection/>
  <EdgeSetTopologyContainer name="topology" position="@loader.position" edges="@loader.edges"/>
  <MechanicalObject name="dofs" template="Vec3"/>
  <FixedProjectiveConstraint indices="0"/>
  <DiagonalMass name="mass" totalMass="1e-3"/>
  <Node name="extensionsNode">
    <MechanicalObject template="Vec1" name="extensionsDOF"/>
    <DistanceMapping name="distanceMapping" topology="@../topology"/>
    <UniformLagrangianConstraint template="Vec1" iterative="false"/>
  </Node>
</Node>)";
}

struct WireRun {
    double worstSegmentError = 0; ///< largest |l_i - L/19| over the run (m)
    double lowestEnd = 0;         ///< the free end's lowest y (m)
};

WireRun swingWire(const std::string& dt, int steps) {
    auto sim = test::makeSimulation(inextensibleWire(dt));
    WireRun run;
    for (int s = 0; s < steps; ++s) {
        sim->step();
        const std::vector<Vec3> x = test::componentAt<MechanicalState>(*sim, "/root/dofs").centers();
        for (std::size_t i = 0; i + 1 < x.size(); ++i)
            run.worstSegmentError = std::max(run.worstSegmentError, std::abs((x[i + 1] - x[i]).norm() - 1.0 / 19));
        run.lowestEnd = std::min(run.lowestEnd, x.back().y());
    }
    return run;
}

TEST(UniformLagrangianConstraint, KeepsSofasInextensibleWireItsLength) {
    // The rows are linearised at each step's free positions: what is left is
    // second order in the step's motion across the segments.
    const WireRun fine = swingWire("0.001", 1000);
    // SOFA's step: at t = 0.74 s the whipping end moves more than a segment in
    // a step and the last segment is left at twice its length (measured, at
    // both levels and both layouts alike); the wire swings on.
    const WireRun sofa = swingWire("0.01", 100);
    std::printf("inextensible wire over 1 s (segments of %.4f m): largest segment error %.2e m at dt = 1 ms, %.2e "
                "m at SOFA's 10 ms; the free end down to y = %.3f, %.3f m\n",
                1.0 / 19, fine.worstSegmentError, sofa.worstSegmentError, fine.lowestEnd, sofa.lowestEnd);
    EXPECT_LT(fine.worstSegmentError, 1e-6);
    EXPECT_TRUE(std::isfinite(sofa.worstSegmentError));
    EXPECT_LT(fine.lowestEnd, -0.8); // it swung down
    EXPECT_LT(sofa.lowestEnd, -0.8);
}

/// A 10 cm cube, its bottom face fixed, its top corner 7 attached to a point
/// 2 mm off it: a small deformation. `method` is the FEM's.
std::string pulledCube(const std::string& correction, const std::string& method) {
    return R"(<Node name="root" dt="0.01" gravity="0 0 0">
  <FreeMotionAnimationLoop/> <BlockGaussSeidelConstraintSolver name="solver" maxIterations="1000" tolerance="1e-15"/>
  <Node name="anchor"> <MechanicalObject name="point" position="0.052 0.05 0.101"/> </Node>
  <Node name="cube">
    <EulerImplicitSolver rayleighMass="0.5" rayleighStiffness="0.01"/> <SparseLDLSolver/>
    <RegularGridTopology name="grid" n="3 3 3" min="-0.05 -0.05 0" max="0.05 0.05 0.1"/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position"/>
    <UniformMass vertexMass="0.04"/>
    <TetrahedronFEMForceField youngModulus="1e5" poissonRatio="0.3" method=")" +
           method + R"(" topology="@tets"/>
    <BoxROI name="base" box="-1 -1 -0.01 1 1 0.01"/> <FixedProjectiveConstraint indices="@base.indices"/>
    )" + correction +
           R"(
  </Node>
  <BilateralLagrangianConstraint template="Vec3" object1="@anchor/point" object2="@cube/dofs"
                                 first_point="0" second_point="26"/>
</Node>)";
}

std::vector<Vec3> run(const std::string& xml, int steps) {
    auto sim = test::makeSimulation(xml);
    for (int s = 0; s < steps; ++s)
        sim->step();
    return test::componentAt<MechanicalState>(*sim, "/root/cube/dofs").centers();
}

double largestDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        d = std::max(d, (a[i] - b[i]).norm());
    return d;
}

const std::string precomputed = "<PrecomputedConstraintCorrection/>";
const std::string exactCorrection = "<LinearSolverConstraintCorrection/>";

TEST(PrecomputedConstraintCorrection, MatchesTheExactCorrectionOnALinearBody) {
    const std::vector<Vec3> exact = run(pulledCube(exactCorrection, "small"), 30);
    const std::vector<Vec3> rest = run(pulledCube(precomputed, "small"), 30);
    const double linear = largestDistance(exact, rest);
    const double pulled = (exact[26] - Vec3(0.05, 0.05, 0.1)).norm();
    const double corotated =
        largestDistance(run(pulledCube(exactCorrection, "large"), 30), run(pulledCube(precomputed, "large"), 30));
    std::printf("pulled cube (corner moved %.3e m): precomputed against exact, small strain %.2e m, corotational "
                "%.2e m\n",
                pulled, linear, corotated);
    EXPECT_GT(pulled, 1e-3);
    EXPECT_LT(linear, 1e-14);
    EXPECT_LT(corotated, 1e-2 * pulled);
}

/// A soft cube hung by its corner 7 from a fixed point: its diagonal swings
/// down from 54.7 degrees to the vertical (corotational FEM).
std::string hangingCube(const std::string& correction) {
    return test::hangingCubeScene(
        R"(<BlockGaussSeidelConstraintSolver name="solver" maxIterations="1000" tolerance="1e-14"/>)", correction);
}

TEST(PrecomputedConstraintCorrection, DiffersFromTheExactOneUnderALargeRotation) {
    auto exact = test::makeSimulation(hangingCube(exactCorrection));
    auto rest = test::makeSimulation(hangingCube(precomputed));
    double worstCorner = 0;
    for (int s = 0; s < 100; ++s) {
        exact->step();
        rest->step();
        const Vec3 corner = test::componentAt<MechanicalState>(*rest, "/root/cube/dofs").centers()[7];
        worstCorner = std::max(worstCorner, (corner - Vec3(0.05, 0.05, 0.1)).norm());
    }
    const std::vector<Vec3> a = test::componentAt<MechanicalState>(*exact, "/root/cube/dofs").centers();
    const std::vector<Vec3> b = test::componentAt<MechanicalState>(*rest, "/root/cube/dofs").centers();
    const auto tilt = [](const std::vector<Vec3>& x) {
        const Vec3 diagonal = x[0] - x[7];
        return std::acos(-diagonal.z() / diagonal.norm()) * 180 / std::numbers::pi;
    };
    const auto stretch = [](const std::vector<Vec3>& x) {
        return (x[0] - x[7]).norm() / std::sqrt(0.03) - 1;
    };
    std::printf("hanging cube after 1 s (its diagonal from 54.7 degrees): exact correction %.2f degrees, stretch "
                "%.2e; precomputed %.2f degrees, stretch %.2e; far corners apart by %.3e m, corner on the anchor "
                "to %.2e m\n",
                tilt(a), stretch(a), tilt(b), stretch(b), (a[0] - b[0]).norm(), worstCorner);
    EXPECT_LT(worstCorner, 1e-9); // the attachment holds with either compliance
    // The exact compliance lets the corotational cube turn freely and it hangs;
    // the rest one resists the turn as if it were a deformation: it creeps.
    EXPECT_LT(tilt(a), 1.0);
    EXPECT_GT(tilt(b), 30.0);
}

void expectSceneError(const std::string& xml, const std::string& part) {
    try {
        auto sim = test::makeSimulation(xml);
        sim->step();
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("PrecomputedConstraintCorrection"), std::string::npos) << e.what();
    }
}

TEST(PrecomputedConstraintCorrection, RefusesWhatItCannotHonour) {
    expectSceneError(hangingCube(R"(<PrecomputedConstraintCorrection rotations="1"/>)"), "rotations is not supported");
    expectSceneError(hangingCube(R"(<PrecomputedConstraintCorrection fileCompliance="cube-24-0.01.comp"/>)"),
                     "fileCompliance is not supported");
    expectSceneError(hangingCube(R"(<PrecomputedConstraintCorrection fileDir="/tmp"/>)"), "fileDir is not supported");
}

TEST(PrecomputedConstraintCorrection, RefusesADenseComplianceAbove512MiB) {
    // 14^3 nodes: 8232 DOFs, all free, 8232^2 entries of 8 bytes = 517 MiB.
    expectSceneError(R"(<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <FreeMotionAnimationLoop/> <BlockGaussSeidelConstraintSolver/>
  <Node name="cube">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <RegularGridTopology name="grid" n="14 14 14" min="0 0 0" max="1 1 1"/>
    <MechanicalObject name="dofs" position="@grid.position"/>
    <UniformMass vertexMass="0.001"/>
    <FixedLagrangianConstraint indices="0"/>
    <PrecomputedConstraintCorrection/>
  </Node>
</Node>)",
                     "above 512 MiB");
}

} // namespace
} // namespace flexgraph
