// SOFA's Lagrangian route (framework/lagrangian, components/lagrangian):
// free motion, then contact and attachment constraints solved by projected
// Gauss-Seidel and applied through the constraint corrections.
//   incline     a stiff block on a plane tilted by 30 degrees (gravity
//               tilted instead): with mu = 0.3 it slides at
//               g (sin 30 - mu cos 30), within 1 %; with mu = 0.7 (above
//               tan 30) it stays; with the exact (LinearSolver...) and the
//               diagonal (Uncoupled...) corrections;
//   attachment  a cube hung from a fixed point by BilateralLagrangianConstraint
//               keeps its corner on the point;
//   velocity    SOFA's solveVelocityConstraintFirst: the same Coulomb rate;
//               the same motion as the position level for the deformable
//               block (backward Euler's free motion is q0 + h v_free) and
//               for the rigid one, which does not turn; refused after a
//               static free motion;
//   determinism two runs give bit-identical positions;
//   errors      a constrained body without a correction, Lagrangian contact
//               under the default loop, bilateral constraints under
//               LCPConstraintSolver: each a located error.
// The incline's block is both a deformable one (8 nodes, exact correction)
// and a rigid frame with mapped corners (diagonal correction).

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "framework/core/Error.h"
#include "framework/io/ResultReporter.h"
#include "framework/mechanics/MechanicalState.h"

#include "support/LagrangianScenes.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double g = 9.81;
constexpr double incline = std::numbers::pi / 6; // 30 degrees

using test::deformableBlock; // LagrangianScenes.h

/// The same cube as one rigid frame (1 kg, a cube's inertia a^2/6 per unit
/// mass) with its corners mapped (RigidMapping, local coordinates), SOFA's
/// usual setting for
/// the diagonal correction.
std::string rigidBlock(const std::string& correction) {
    return R"(
  <Node name="block">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" template="Rigid3" position="0 0 0.051  0 0 0 1"/>
    <UniformMass vertexMass="1 1 0.0016667 0 0 0 0.0016667 0 0 0 0.0016667"/>
    )" + correction +
           R"(
    <Node name="corners">
      <MechanicalObject name="points" position="-0.05 -0.05 -0.05  0.05 -0.05 -0.05  -0.05 0.05 -0.05
        0.05 0.05 -0.05  -0.05 -0.05 0.05  0.05 -0.05 0.05  -0.05 0.05 0.05  0.05 0.05 0.05"/>
      <PointCollisionModel/>
      <RigidMapping/>
    </Node>
  </Node>)";
}

/// The block resting on a static floor at z = 0, 1 mm up (the contact
/// distance), under gravity tilted by 30 degrees about y.
const std::string gaussSeidel = R"(<BlockGaussSeidelConstraintSolver maxIterations="5000" tolerance="1e-13"/>)";

std::string blockOnIncline(double mu, const std::string& block, double dt = 0.01,
                           const std::string& loop = "<FreeMotionAnimationLoop/>",
                           const std::string& solver = gaussSeidel) {
    const std::string gravity = std::to_string(g * std::sin(incline)) + " 0 " + std::to_string(-g * std::cos(incline));
    return R"(<Node name="root" dt=")" + std::to_string(dt) + R"(" gravity=")" + gravity + R"(">
  )" + loop +
           R"(
  )" + solver +
           R"(
  <CollisionPipeline name="pipeline"/> <BruteForceBroadPhase/> <BVHNarrowPhase/>
  <MinProximityIntersection alarmDistance="0.01" contactDistance="0.001"/>
  <CollisionResponse response="FrictionContactConstraint" responseParams="mu=)" +
           std::to_string(mu) + R"("/>
  <Node name="floor">
    <MechanicalObject position="-2 -1 0  2 -1 0  2 1 0  -2 1 0"/>
    <MeshTopology triangles="0 1 2  0 2 3"/>
    <TriangleCollisionModel moving="false" simulated="false"/>
  </Node>)" +
           block + R"(
</Node>)";
}

const std::string exact = deformableBlock("<LinearSolverConstraintCorrection/>");
const std::string diagonal = rigidBlock("<UncoupledConstraintCorrection/>");

/// The block's mean velocity (m/s), its momentum over its mass: the
/// frame's own, or the mean of the nodes' (of equal masses).
Vec3 meanVelocity(Simulation& sim) {
    const auto& dofs = test::componentAt<MechanicalState>(sim, "/root/block/dofs");
    std::vector<double> v(static_cast<std::size_t>(dofs.dofCount()));
    dofs.writeVelocities(v.data());
    if (dofs.kind() == StateKind::Rigid3)
        return Vec3(v[0], v[1], v[2]);
    Vec3 mean = Vec3::Zero();
    for (std::size_t i = 0; i < v.size(); i += 3)
        mean += Vec3(v[i], v[i + 1], v[i + 2]);
    return mean / static_cast<double>(v.size() / 3);
}

/// The block's contact points: its nodes, or its mapped corners.
std::vector<Vec3> contactPoints(Simulation& sim) {
    const auto& dofs = test::componentAt<MechanicalState>(sim, "/root/block/dofs");
    if (dofs.kind() == StateKind::Rigid3)
        return test::componentAt<MechanicalState>(sim, "/root/block/corners/points").centers();
    return dofs.centers();
}

double lowestZ(Simulation& sim) {
    double z = 1;
    for (const Vec3& x : contactPoints(sim))
        z = std::min(z, x.z());
    return z;
}

const std::string positionLevel = "<FreeMotionAnimationLoop/>";
const std::string velocityLevel = R"(<FreeMotionAnimationLoop solveVelocityConstraintFirst="1"/>)";

void expectSlidingAtCoulombRate(const std::string& correction, const std::string& loop = positionLevel) {
    const double mu = 0.3;
    auto sim = test::makeSimulation(blockOnIncline(mu, correction, 0.01, loop));
    const int steps = 50;
    double lowest = 1;
    for (int s = 0; s < steps; ++s) {
        sim->step();
        lowest = std::min(lowest, lowestZ(*sim));
    }
    const double expected = g * (std::sin(incline) - mu * std::cos(incline));
    const Vec3 v = meanVelocity(*sim);
    const double measured = v.x() / (steps * sim->dt());
    std::printf("mu %.1f, %s block, %s level: acceleration %.5f m/s^2 (Coulomb: %.5f), normal speed %.2e m/s, "
                "lowest point %.4e m\n",
                mu, correction == exact ? "deformable" : "rigid", loop == positionLevel ? "position" : "velocity",
                measured, expected, v.z(), lowest);
    EXPECT_NEAR(measured, expected, 0.01 * expected);
    EXPECT_LT(std::abs(v.z()), 1e-3);
    EXPECT_GT(lowest, 0.0009); // held at the contact distance, 1 mm
}

TEST(LagrangianContact, BlockSlidesDownAnInclineAtCoulombsRate) {
    expectSlidingAtCoulombRate(exact);
}

TEST(LagrangianContact, BlockSlidesAtCoulombsRateWithTheDiagonalCorrection) {
    expectSlidingAtCoulombRate(diagonal);
}

TEST(LagrangianContact, BlockStaysOnAnInclineBelowTheFrictionAngle) {
    for (const std::string& correction : {exact, diagonal}) {
        auto sim = test::makeSimulation(blockOnIncline(0.7, correction));
        const std::vector<Vec3> start = contactPoints(*sim);
        for (int s = 0; s < 50; ++s)
            sim->step();
        const std::vector<Vec3> end = contactPoints(*sim);
        double slip = 0;
        for (std::size_t i = 0; i < start.size(); ++i)
            slip = std::max(slip, std::abs(end[i].x() - start[i].x()));
        std::printf("mu 0.7, %s block: largest slip after 0.5 s %.3e m\n", correction == exact ? "deformable" : "rigid",
                    slip);
        EXPECT_LT(slip, 1e-4); // the block's own elastic sag is ~1e-6 m
    }
}

TEST(LagrangianVelocityLevel, BlockSlidesAtCoulombsRate) {
    expectSlidingAtCoulombRate(exact, velocityLevel);
    expectSlidingAtCoulombRate(diagonal, velocityLevel);
}

/// The largest distance (m) between the block's contact points after 50
/// steps at the position level and at the velocity level.
double levelDifference(const std::string& block) {
    std::vector<std::vector<Vec3>> ends;
    for (const std::string& loop : {positionLevel, velocityLevel}) {
        auto sim = test::makeSimulation(blockOnIncline(0.3, block, 0.01, loop));
        for (int s = 0; s < 50; ++s)
            sim->step();
        ends.push_back(contactPoints(*sim));
    }
    double largest = 0;
    for (std::size_t i = 0; i < ends[0].size(); ++i)
        largest = std::max(largest, (ends[0][i] - ends[1][i]).norm());
    return largest;
}

TEST(LagrangianVelocityLevel, MatchesThePositionLevelWhereTheyCoincide) {
    // The deformable block's nodes are independent Vec3 DOFs: x0 + h (v_free + dv)
    // is x_free + h dv, the position level's, to round-off.
    const double deformable = levelDifference(exact);
    // The rigid block's orientation would compose exp(h (w + dw)) against
    // exp(h dw) exp(h w), but it slides without turning: the same again.
    const double rigid = levelDifference(diagonal);
    std::printf("position against velocity level after 0.5 s: deformable %.2e m, rigid %.2e m\n", deformable, rigid);
    EXPECT_LT(deformable, 1e-10);
    EXPECT_LT(rigid, 1e-10);
}

TEST(LagrangianVelocityLevel, IsRefusedAfterAStaticFreeMotion) {
    std::string block = deformableBlock("<LinearSolverConstraintCorrection/>");
    // Held by its top face so that the static free motion has an equilibrium (its sag).
    block.replace(block.find("<EulerImplicitSolver/>"), 22,
                  R"(<StaticSolver/> <FixedProjectiveConstraint indices="4 5 6 7"/>)");
    try {
        auto sim = test::makeSimulation(blockOnIncline(0.3, block, 0.01, velocityLevel));
        for (int s = 0; s < 5; ++s)
            sim->step();
        FAIL() << "no error";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("/root/block/StaticSolver"), std::string::npos) << what;
        EXPECT_NE(what.find("is not q0 + h v_free"), std::string::npos) << what;
    }
}

TEST(LagrangianContact, RerunsAreBitIdentical) {
    std::vector<std::vector<Vec3>> runs;
    for (int run = 0; run < 2; ++run) {
        auto sim = test::makeSimulation(blockOnIncline(0.3, exact));
        for (int s = 0; s < 10; ++s)
            sim->step();
        runs.push_back(test::componentAt<MechanicalState>(*sim, "/root/block/dofs").centers());
    }
    for (std::size_t i = 0; i < runs[0].size(); ++i)
        EXPECT_EQ(runs[0][i], runs[1][i]) << "point " << i;
}

// ImprovedJacobiConstraintSolver (ProjectedJacobi.h) on the same problems:
// the same answer as Gauss-Seidel to the solvers' tolerance, at a measured
// number of iterations against Gauss-Seidel's sweeps. Four contacts on one
// body couple strongly (W_nn's off-diagonal terms near its diagonal), where
// plain Jacobi overshoots; SOFA's spectral correction is capped at 1 on
// compliances far below 1 m/N, so its factor sets the step here.
const std::string jacobi = R"(<ImprovedJacobiConstraintSolver maxIterations="50000" tolerance="1e-14"
    useSpectralCorrection="true" spectralCorrectionFactor="0.4"/>)";

struct InclineRun {
    std::vector<Vec3> points;
    Vec3 velocity;
    double meanIterations = 0;
    bool converged = true;
};

InclineRun runIncline(double mu, const std::string& block, const std::string& solver, int steps) {
    auto sim = test::makeSimulation(blockOnIncline(mu, block, 0.01, "<FreeMotionAnimationLoop/>", solver));
    const auto& loop = test::componentAt<ResultReporter>(*sim, "/root/FreeMotionAnimationLoop");
    InclineRun run;
    for (int s = 0; s < steps; ++s) {
        sim->step();
        const auto result = loop.result();
        run.meanIterations += result["solverIterations"].get<double>() / steps;
        run.converged =
            run.converged && (result["constraintRows"].get<int>() == 0 || result["solverConverged"].get<bool>());
    }
    run.points = contactPoints(*sim);
    run.velocity = meanVelocity(*sim);
    return run;
}

double largestDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        d = std::max(d, (a[i] - b[i]).norm());
    return d;
}

TEST(LagrangianJacobi, SlidesAtCoulombsRateAsGaussSeidelDoes) {
    const double mu = 0.3, expected = g * (std::sin(incline) - mu * std::cos(incline));
    for (const std::string& block : {exact, diagonal}) {
        const int steps = 50;
        const InclineRun gs = runIncline(mu, block, gaussSeidel, steps);
        const InclineRun jc = runIncline(mu, block, jacobi, steps);
        const double measured = jc.velocity.x() / (steps * 0.01);
        const double apart = largestDistance(gs.points, jc.points);
        std::printf("mu 0.3, %s block: Jacobi acceleration %.5f m/s^2 (Coulomb %.5f), %.1f iterations a step "
                    "against Gauss-Seidel's %.1f sweeps; positions apart by %.2e m after 0.5 s\n",
                    block == exact ? "deformable" : "rigid", measured, expected, jc.meanIterations, gs.meanIterations,
                    apart);
        EXPECT_TRUE(jc.converged);
        EXPECT_NEAR(measured, expected, 0.01 * expected);
        EXPECT_LT(apart, 1e-9);
    }
}

TEST(LagrangianJacobi, StaysBelowTheFrictionAngleAsGaussSeidelDoes) {
    for (const std::string& block : {exact, diagonal}) {
        const int steps = 50;
        auto sim = test::makeSimulation(blockOnIncline(0.7, block));
        const std::vector<Vec3> start = contactPoints(*sim);
        const InclineRun gs = runIncline(0.7, block, gaussSeidel, steps);
        const InclineRun jc = runIncline(0.7, block, jacobi, steps);
        double slip = 0;
        for (std::size_t i = 0; i < start.size(); ++i)
            slip = std::max(slip, std::abs(jc.points[i].x() - start[i].x()));
        const double apart = largestDistance(gs.points, jc.points);
        std::printf("mu 0.7, %s block: Jacobi slip after 0.5 s %.3e m, %.1f iterations a step (Gauss-Seidel "
                    "%.1f); apart from Gauss-Seidel by %.2e m\n",
                    block == exact ? "deformable" : "rigid", slip, jc.meanIterations, gs.meanIterations, apart);
        EXPECT_TRUE(jc.converged);
        EXPECT_LT(slip, 1e-4);
        EXPECT_LT(apart, 1e-9);
    }
}

/// A soft cube hung by its corner 7 from a fixed point (LagrangianScenes.h).
std::string attachedCube() {
    return test::hangingCubeScene(R"(<BlockGaussSeidelConstraintSolver maxIterations="1000" tolerance="1e-14"/>)");
}

TEST(LagrangianAttachment, HangingCubeKeepsItsCornerOnTheAnchor) {
    auto sim = test::makeSimulation(attachedCube());
    double worst = 0;
    for (int s = 0; s < 100; ++s) {
        sim->step();
        const Vec3 corner = test::componentAt<MechanicalState>(*sim, "/root/cube/dofs").centers()[7];
        worst = std::max(worst, (corner - Vec3(0.05, 0.05, 0.1)).norm());
    }
    const std::vector<Vec3> x = test::componentAt<MechanicalState>(*sim, "/root/cube/dofs").centers();
    std::printf("corner's largest distance from the anchor over 1 s: %.2e m; far corner at z = %.4f m\n", worst,
                x[0].z());
    EXPECT_LT(worst, 1e-9);
    EXPECT_LT(x[0].z(), 0.0); // the cube swung down under its corner
}

TEST(LagrangianJacobi, HangingCubeKeepsItsCornerOnTheAnchor) {
    std::string xml = attachedCube();
    const std::string gs = R"(<BlockGaussSeidelConstraintSolver maxIterations="1000" tolerance="1e-14"/>)";
    xml.replace(xml.find(gs), gs.size(), R"(<ImprovedJacobiConstraintSolver maxIterations="1000" tolerance="1e-14"/>)");
    auto sim = test::makeSimulation(xml);
    auto reference = test::makeSimulation(attachedCube());
    const auto& loop = test::componentAt<ResultReporter>(*sim, "/root/FreeMotionAnimationLoop");
    double worst = 0, iterations = 0;
    for (int s = 0; s < 100; ++s) {
        sim->step();
        reference->step();
        iterations = std::max(iterations, loop.result()["solverIterations"].get<double>());
        const Vec3 corner = test::componentAt<MechanicalState>(*sim, "/root/cube/dofs").centers()[7];
        worst = std::max(worst, (corner - Vec3(0.05, 0.05, 0.1)).norm());
    }
    const double apart = largestDistance(test::componentAt<MechanicalState>(*sim, "/root/cube/dofs").centers(),
                                         test::componentAt<MechanicalState>(*reference, "/root/cube/dofs").centers());
    std::printf("Jacobi: corner's largest distance from the anchor over 1 s %.2e m, at most %.0f iterations a "
                "step; apart from Gauss-Seidel by %.2e m\n",
                worst, iterations, apart);
    EXPECT_LT(worst, 1e-9);
    EXPECT_LT(apart, 1e-9);
}

void expectSceneError(const std::string& xml, const std::string& part) {
    try {
        auto sim = test::makeSimulation(xml);
        sim->step();
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
}

TEST(LagrangianErrors, AreLocated) {
    expectSceneError(blockOnIncline(0.3, deformableBlock("")), "has no constraint correction");
    expectSceneError(blockOnIncline(0.3, exact, 0.01, "<DefaultAnimationLoop/>"),
                     "Lagrangian constraints are solved by FreeMotionAnimationLoop");
    std::string lcp = attachedCube();
    const std::string gs = R"(<BlockGaussSeidelConstraintSolver maxIterations="1000" tolerance="1e-14"/>)";
    lcp.replace(lcp.find(gs), gs.size(), "<LCPConstraintSolver/>");
    expectSceneError(lcp, "solves contacts only");
}

} // namespace
} // namespace flexgraph
