// The unbuilt Gauss-Seidel (components/lagrangian/ComplianceOperator.h):
// the same sweeps as with W formed, from each system's compliance columns
// C_s H_i^T, W never formed.
//   same sweeps  on the incline (a block sliding at Coulomb's rate, mu = 0.3,
//                and sticking, mu = 0.7; deformable with the exact
//                correction, rigid with the diagonal one) and the hanging
//                cube's attachment: from the same state the same multipliers
//                to 1e-12 relative in the same sweeps; over the run the same
//                positions to 1e-12 m, the multipliers to 1e-8 relative and
//                the mean sweeps within 2 % or 0.1 a step (expectSameSolve
//                says why not closer), at the position and the velocity
//                level; the slide at g (sin 30 - mu cos 30) within 1 %;
//   LCP          LCPConstraintSolver build_lcp="0" moves the blocks as with
//                W formed, to 1e-12 m; the tag and GenericConstraintSolver's
//                resolutionMethod="UnbuiltGaussSeidel" are the same solve,
//                bit for bit;
//   large        a rigid 1 kg plate resting on 3136 mapped points, 9408
//                rows (above the 8192 a formed W may have; the Gauss-Seidel
//                solver goes unbuilt by itself above 2048): the normal
//                forces carry its weight within 1 %; a solver that needs W
//                formed is refused there, as is a problem whose columns
//                exceed 512 MiB, each with a located error.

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
constexpr double incline = std::numbers::pi / 6;

const std::string dense =
    R"(<BlockGaussSeidelConstraintSolver name="solver" maxIterations="5000" tolerance="1e-13" computeConstraintForces="1"/>)";
const std::string unbuilt =
    R"(<UnbuiltGaussSeidelConstraintSolver name="solver" maxIterations="5000" tolerance="1e-13" computeConstraintForces="1"/>)";
const std::string unbuiltMethod = R"(<BlockGaussSeidelConstraintSolver name="solver" maxIterations="5000"
    tolerance="1e-13" computeConstraintForces="1" resolutionMethod="UnbuiltGaussSeidel"/>)";

/// The 10 cm, 1 kg cube of 8 nodes (LagrangianScenes.h) with the exact correction.
const std::string deformableBlock = test::deformableBlock("<LinearSolverConstraintCorrection/>");

/// The same cube as a rigid frame with mapped corners and the diagonal correction.
const std::string rigidBlock = R"(
  <Node name="block">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" template="Rigid3" position="0 0 0.051  0 0 0 1"/>
    <UniformMass vertexMass="1 1 0.0016667 0 0 0 0.0016667 0 0 0 0.0016667"/>
    <UncoupledConstraintCorrection/>
    <Node name="corners">
      <MechanicalObject name="points" position="-0.05 -0.05 -0.05  0.05 -0.05 -0.05  -0.05 0.05 -0.05
        0.05 0.05 -0.05  -0.05 -0.05 0.05  0.05 -0.05 0.05  -0.05 0.05 0.05  0.05 0.05 0.05"/>
      <PointCollisionModel/>
      <RigidMapping/>
    </Node>
  </Node>)";

std::string contactScene(const std::string& gravity, double mu, const std::string& solver, const std::string& body,
                         const std::string& loop = "<FreeMotionAnimationLoop/>") {
    return R"(<Node name="root" dt="0.01" gravity=")" + gravity + R"(">
  )" + loop +
           " " + solver + R"(
  <CollisionPipeline/> <BruteForceBroadPhase/> <BVHNarrowPhase/>
  <MinProximityIntersection alarmDistance="0.01" contactDistance="0.001"/>
  <CollisionResponse response="FrictionContactConstraint" responseParams="mu=)" +
           std::to_string(mu) + R"("/>
  <Node name="floor">
    <MechanicalObject position="-10 -10 0  10 -10 0  0 10 0"/>
    <MeshTopology triangles="0 1 2"/>
    <TriangleCollisionModel moving="false" simulated="false"/>
  </Node>)" +
           body + "\n</Node>";
}

std::string onIncline(double mu, const std::string& solver, const std::string& block,
                      const std::string& loop = "<FreeMotionAnimationLoop/>") {
    const std::string gravity = std::to_string(g * std::sin(incline)) + " 0 " + std::to_string(-g * std::cos(incline));
    return contactScene(gravity, mu, solver, block, loop);
}

/// The hanging cube (LagrangianScenes.h), in node "block" as the other scenes here.
std::string attachedCube(const std::string& solver) {
    return test::hangingCubeScene(solver, "<LinearSolverConstraintCorrection/>", "block");
}

std::vector<double> constraintForces(Simulation& sim) {
    BaseData* field = test::findByPath(sim.root(), "/root/solver")->findField("constraintForces");
    return field == nullptr ? std::vector<double>() : dynamic_cast<Data<std::vector<double>>&>(*field).value();
}

struct SolveRun {
    std::vector<std::vector<double>> lambdas; ///< each step's multipliers
    std::vector<int> sweeps;                  ///< each step's
    std::vector<Vec3> positions;              ///< the block's DOFs at the end
    double velocityX = 0;                     ///< the block's mean velocity along the slope (m/s)
};

SolveRun run(const std::string& xml, int steps) {
    auto sim = test::makeSimulation(xml);
    const auto& loop = test::componentAt<ResultReporter>(*sim, "/root/FreeMotionAnimationLoop");
    SolveRun r;
    for (int s = 0; s < steps; ++s) {
        sim->step();
        const auto result = loop.result();
        r.sweeps.push_back(result["constraintRows"].get<int>() > 0 ? result["solverIterations"].get<int>() : 0);
        r.lambdas.push_back(result["constraintRows"].get<int>() > 0 ? constraintForces(*sim) : std::vector<double>());
    }
    const auto& dofs = test::componentAt<MechanicalState>(*sim, "/root/block/dofs");
    r.positions = dofs.centers();
    std::vector<double> v(static_cast<std::size_t>(dofs.dofCount()));
    dofs.writeVelocities(v.data());
    const std::size_t stride = dofs.kind() == StateKind::Rigid3 ? v.size() : 3;
    for (std::size_t i = 0; i < v.size(); i += stride)
        r.velocityX += v[i] * static_cast<double>(stride) / static_cast<double>(v.size());
    return r;
}

struct Comparison {
    double firstLambda = 0; ///< at the first constrained step, from the same state: the largest
                            ///< multiplier difference over the step's largest multiplier
    bool firstSweepsSame = false;
    double lambda = 0;   ///< the same over every step
    int sameSweeps = 0;  ///< the steps with the same sweeps
    double position = 0; ///< the largest position difference at the end (m)
};

double relativeDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double scale = 0, apart = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        scale = std::max(scale, std::abs(a[i]));
        apart = std::max(apart, std::abs(a[i] - b[i]));
    }
    return scale > 0 ? apart / scale : apart;
}

Comparison compare(const SolveRun& a, const SolveRun& b) {
    Comparison c;
    bool first = true;
    for (std::size_t s = 0; s < a.lambdas.size(); ++s) {
        c.sameSweeps += a.sweeps[s] == b.sweeps[s] ? 1 : 0;
        EXPECT_EQ(a.lambdas[s].size(), b.lambdas[s].size()) << "step " << s;
        if (a.lambdas[s].size() != b.lambdas[s].size() || a.lambdas[s].empty())
            continue;
        const double apart = relativeDifference(a.lambdas[s], b.lambdas[s]);
        if (first) {
            c.firstLambda = apart;
            c.firstSweepsSame = a.sweeps[s] == b.sweeps[s];
            first = false;
        }
        c.lambda = std::max(c.lambda, apart);
    }
    for (std::size_t i = 0; i < a.positions.size(); ++i)
        c.position = std::max(c.position, (a.positions[i] - b.positions[i]).norm());
    return c;
}

/// The same solve, formed and unbuilt. From the same state (the first
/// constrained step) they agree to round-off with the same sweeps; after
/// it, each run's own round-off changes the states by ~1e-16 m, which the
/// ill-conditioned problems (four contacts on one stiff or rigid block, W
/// near singular) amplify in the multipliers; and a solve that stops at
/// its tolerance then stops a sweep apart now and then.
void expectSameSolve(const std::string& name, const std::string& denseXml, const std::string& unbuiltXml, int steps,
                     SolveRun* unbuiltRun = nullptr) {
    const SolveRun d = run(denseXml, steps), u = run(unbuiltXml, steps);
    const Comparison c = compare(d, u);
    double sweeps = 0, unbuiltSweeps = 0;
    for (std::size_t s = 0; s < d.sweeps.size(); ++s) {
        sweeps += static_cast<double>(d.sweeps[s]) / steps;
        unbuiltSweeps += static_cast<double>(u.sweeps[s]) / steps;
    }
    std::printf(
        "%s: first solve's multipliers apart by %.2e (relative), same sweeps %s; over %d steps multipliers "
        "apart by %.2e, the same sweeps in %d steps; positions apart by %.2e m; %.2f sweeps a step (unbuilt %.2f)\n",
        name.c_str(), c.firstLambda, c.firstSweepsSame ? "yes" : "no", steps, c.lambda, c.sameSweeps, c.position,
        sweeps, unbuiltSweeps);
    EXPECT_LT(c.firstLambda, 1e-12) << name;
    EXPECT_TRUE(c.firstSweepsSame) << name;
    EXPECT_LT(c.lambda, 1e-8) << name;
    // Within 2 %, or one sweep apart in at most a tenth of the steps where a solve takes a couple.
    EXPECT_NEAR(unbuiltSweeps, sweeps, std::max(0.02 * sweeps, 0.1)) << name;
    EXPECT_LT(c.position, 1e-12) << name;
    EXPECT_GT(sweeps, 1.0) << name; // a real iterative solve
    if (unbuiltRun != nullptr)
        *unbuiltRun = u;
}

TEST(LagrangianUnbuilt, SlidesAsTheDenseSolveAtCoulombsRate) {
    const double mu = 0.3, expected = g * (std::sin(incline) - mu * std::cos(incline));
    const int steps = 50;
    for (const std::string& block : {deformableBlock, rigidBlock}) {
        const std::string name = block == deformableBlock ? "deformable" : "rigid";
        SolveRun u;
        expectSameSolve("slide, " + name, onIncline(mu, dense, block), onIncline(mu, unbuilt, block), steps, &u);
        const double measured = u.velocityX / (steps * 0.01);
        std::printf("slide, %s: unbuilt acceleration %.5f m/s^2 (Coulomb %.5f)\n", name.c_str(), measured, expected);
        EXPECT_NEAR(measured, expected, 0.01 * expected);
    }
}

TEST(LagrangianUnbuilt, SlidesAsTheDenseSolveAtTheVelocityLevel) {
    const std::string loop = R"(<FreeMotionAnimationLoop solveVelocityConstraintFirst="1"/>)";
    for (const std::string& block : {deformableBlock, rigidBlock})
        expectSameSolve(std::string("velocity level, ") + (block == deformableBlock ? "deformable" : "rigid"),
                        onIncline(0.3, dense, block, loop), onIncline(0.3, unbuilt, block, loop), 50);
}

TEST(LagrangianUnbuilt, SticksAsTheDenseSolve) {
    for (const std::string& block : {deformableBlock, rigidBlock})
        expectSameSolve(std::string("stick, ") + (block == deformableBlock ? "deformable" : "rigid"),
                        onIncline(0.7, dense, block), onIncline(0.7, unbuilt, block), 50);
}

TEST(LagrangianUnbuilt, HoldsTheAttachmentAsTheDenseSolve) {
    const std::string tight = R"(maxIterations="1000" tolerance="1e-14" computeConstraintForces="1"/>)";
    expectSameSolve("attachment", attachedCube(R"(<BlockGaussSeidelConstraintSolver name="solver" )" + tight),
                    attachedCube(R"(<UnbuiltGaussSeidelConstraintSolver name="solver" )" + tight), 100);
}

TEST(LagrangianUnbuilt, TheResolutionMethodAndTheTagAreTheSameSolve) {
    const SolveRun a = run(onIncline(0.3, unbuilt, deformableBlock), 20);
    const SolveRun b = run(onIncline(0.3, unbuiltMethod, deformableBlock), 20);
    EXPECT_EQ(a.lambdas, b.lambdas);
    EXPECT_EQ(a.sweeps, b.sweeps);
}

TEST(LagrangianUnbuilt, LcpWithoutBuildingWMovesAsWithIt) {
    // LCPConstraintSolver exports no multipliers: its positions and sweeps are compared.
    const std::string lcp = R"(<LCPConstraintSolver name="solver" mu="0.3" tolerance="1e-13" maxIt="5000")";
    for (const std::string& block : {deformableBlock, rigidBlock}) {
        const SolveRun built = run(onIncline(0.3, lcp + "/>", block), 50);
        const SolveRun unbuiltRun = run(onIncline(0.3, lcp + R"( build_lcp="0"/>)", block), 50);
        const Comparison c = compare(built, unbuiltRun);
        std::printf("LCP, %s: positions apart by %.2e m after 50 steps, the same sweeps in %d steps\n",
                    block == deformableBlock ? "deformable" : "rigid", c.position, c.sameSweeps);
        EXPECT_LT(c.position, 1e-12);
        EXPECT_EQ(built.sweeps.front(), unbuiltRun.sweeps.front());
    }
}

/// A rigid 1 kg plate, `side` x `side` points 1 cm apart mapped on it
/// (local z = 0), resting at the contact distance on the floor.
std::string pointPlate(int side) {
    const double a = 0.01 * side; // its side (m): a thin square plate's inertia m a^2 / 12
    std::string points;
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j)
            points += std::to_string(0.01 * (i - 0.5 * (side - 1))) + " " +
                      std::to_string(0.01 * (j - 0.5 * (side - 1))) + " 0 ";
    const std::string ixx = std::to_string(a * a / 12), izz = std::to_string(a * a / 6);
    return R"(
  <Node name="block">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" template="Rigid3" position="0 0 0.001  0 0 0 1"/>
    <UniformMass vertexMass="1 1 )" +
           ixx + " 0 0 0 " + ixx + " 0 0 0 " + izz + R"("/>
    <UncoupledConstraintCorrection/>
    <Node name="points">
      <MechanicalObject name="points" position=")" +
           points + R"("/>
      <PointCollisionModel/>
      <RigidMapping/>
    </Node>
  </Node>)";
}

TEST(LagrangianUnbuilt, CarriesAPlateOnMoreRowsThanAFormedWMayHave) {
    const std::string solver =
        R"(<BlockGaussSeidelConstraintSolver name="solver" maxIterations="2000" tolerance="1e-12" computeConstraintForces="1"/>)";
    auto sim = test::makeSimulation(contactScene("0 0 -9.81", 0.5, solver, pointPlate(56)));
    const auto& loop = test::componentAt<ResultReporter>(*sim, "/root/FreeMotionAnimationLoop");
    for (int s = 0; s < 5; ++s)
        sim->step();
    const auto result = loop.result();
    const std::vector<double> lambda = constraintForces(*sim);
    double normal = 0, tangent = 0;
    for (std::size_t i = 0; i < lambda.size(); i += 3) {
        normal += lambda[i];
        tangent = std::max(tangent, std::hypot(lambda[i + 1], lambda[i + 2]));
    }
    const double z = test::componentAt<MechanicalState>(*sim, "/root/block/dofs").centers()[0].z();
    std::printf("plate on %d rows: %d sweeps, normal forces %.6f N against its weight %.6f N; largest friction "
                "%.2e N; plate at z = %.6f m\n",
                result["constraintRows"].get<int>(), result["solverIterations"].get<int>(), normal, g, tangent, z);
    EXPECT_EQ(result["constraintRows"].get<int>(), 3 * 56 * 56);
    EXPECT_GT(result["constraintRows"].get<int>(), 8192);
    EXPECT_NEAR(normal, g, 0.01 * g);
    EXPECT_NEAR(z, 0.001, 1e-5); // held at the contact distance
}

void expectSceneError(const std::string& xml, const std::string& part) {
    try {
        auto sim = test::makeSimulation(xml);
        sim->step();
        FAIL() << "no error";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        std::printf("%s\n", what.c_str());
        EXPECT_NE(what.find(part), std::string::npos) << what;
        EXPECT_NE(what.find("test.xml:"), std::string::npos) << what;
    }
}

TEST(LagrangianUnbuilt, TooLargeProblemsAreLocatedErrors) {
    // Jacobi needs W formed: 9408 rows are above its 8192.
    expectSceneError(contactScene("0 0 -9.81", 0.5, "<ImprovedJacobiConstraintSolver/>", pointPlate(56)),
                     "above the 8192");
    // 2916 free points of one system: 8748 rows whose columns take 8748^2 doubles, 584 MiB.
    std::string points;
    for (int i = 0; i < 54; ++i)
        for (int j = 0; j < 54; ++j)
            points += std::to_string(0.01 * i) + " " + std::to_string(0.01 * j) + " 0.001 ";
    const std::string cloud = R"(
  <Node name="block">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" position=")" +
                              points +
                              R"("/>
    <UniformMass vertexMass="0.001"/>
    <UncoupledConstraintCorrection/>
    <PointCollisionModel/>
  </Node>)";
    expectSceneError(contactScene("0 0 -9.81", 0.5, unbuilt, cloud), "exceed 512 MiB");
    // useSVDForRegularization cannot be honoured without W.
    expectSceneError(onIncline(0.3,
                               R"(<UnbuiltGaussSeidelConstraintSolver regularizationTerm="1e-9"
                                  useSVDForRegularization="1"/>)",
                               rigidBlock),
                     "useSVDForRegularization needs W formed");
}

} // namespace
} // namespace flexgraph
