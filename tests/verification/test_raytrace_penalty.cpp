// The penalty response to RayTraceNarrowPhase's deep vertices
// (SurfaceContact.h): a vertex P of one closed surface found inside another
// gets SOFA's quadratic penalty E = k/2 max(0, p)^2, p = d0 + n . (P - Q),
// its hit triangle's weights and its ray's normal frozen at the step start.
//   by hand      a box whose four bottom corners are inside a static box,
//                0.1 m and 5 mm below its top face (the latter within the
//                contact distance, where a barrier pair would act): the
//                energy is the penalty's alone, 4 k/2 (d0 + t)^2, the force
//                on a corner k (d0 + t) along its ray; the finite-difference
//                harness passes, with and without friction;
//   dynamics     a translating rigid box whose bottom face starts 0.1 m
//                inside a static box, under gravity, is out after 2 steps
//                (thrown up: SOFA's penalty releases its energy) and comes
//                to rest on it at the barrier's gap where its 8 pairs carry
//                m g;
//   refusal      under StaticSolver (no step start) a located error.

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "components/collision/SurfaceContact.h"
#include "framework/core/Error.h"
#include "framework/mechanics/MechanicalState.h"

#include "support/ClosedBox.h"
#include "support/DerivativeChecks.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

using test::boxNode;

SurfaceContact& surfaceContactOf(MechanicalSystem& system) {
    for (const ForceField* f : system.forceFields)
        if (const auto* contact = dynamic_cast<const SurfaceContact*>(f))
            return const_cast<SurfaceContact&>(*contact);
    throw std::runtime_error("no SurfaceContact in the system");
}

/// The box [lo, hi] with a vertex at each face's centre, each face a fan of
/// four outward triangles around it: every corner is in two triangles of
/// each of its three faces, so its normal is its diagonal, and every face
/// centre's is its face's. Corners numbered as boxNode's, then the centres
/// of the faces z = lo, z = hi, y = lo, y = hi, x = lo, x = hi.
std::pair<std::string, std::string> fannedBox(const Vec3& lo, const Vec3& hi) {
    std::vector<Vec3> x;
    for (int k = 0; k < 8; ++k)
        x.emplace_back((k % 4 == 1 || k % 4 == 2) ? hi.x() : lo.x(), (k % 4 >= 2) ? hi.y() : lo.y(),
                       k >= 4 ? hi.z() : lo.z());
    const int loops[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    std::string triangles;
    for (const auto& loop : loops) {
        const int centre = static_cast<int>(x.size());
        x.push_back(0.25 * (x[loop[0]] + x[loop[1]] + x[loop[2]] + x[loop[3]]));
        for (int i = 0; i < 4; ++i)
            triangles +=
                std::to_string(centre) + " " + std::to_string(loop[i]) + " " + std::to_string(loop[(i + 1) % 4]) + "  ";
    }
    std::string position;
    for (const Vec3& p : x) {
        char buffer[96];
        std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g  ", p.x(), p.y(), p.z());
        position += buffer;
    }
    return {position, triangles};
}

/// The fanned box A = [0.2, 0.6] x [0.3, 0.8] x [bottom, 1.6] (free points, 1 kg) and
/// the static B = [-1, 1]^3; contactStiffness 2 each, d_c = 0.01 m: k = 4 / 0.01 = 400 N/m.
std::string cornersInABox(double bottom, const std::string& solver, const std::string& params) {
    const auto a = fannedBox({0.2, 0.3, bottom}, {0.6, 0.8, 1.6});
    return R"(<Node name="root" dt="0.01" gravity="0 0 0">
  <CollisionPipeline name="pipeline" contactHessian="exact"/> <BruteForceBroadPhase/> <RayTraceNarrowPhase/>
  <NewProximityIntersection alarmDistance="0.02" contactDistance="0.01"/>
  <CollisionResponse response="PenalityContactForceField" responseParams=")" +
           params + R"("/>
  )" + solver +
           R"( <SparseLDLSolver/>
  <Node name="a">
    <MechanicalObject name="dofs" position=")" +
           a.first + R"("/> <MeshTopology triangles=")" + a.second + R"("/>
    <UniformMass totalMass="1"/> <TriangleOctreeCollisionModel name="m" contactStiffness="2"/>
  </Node>
  )" +
           boxNode("b", {-1, -1, -1}, {1, 1, 1},
                   R"(<TriangleOctreeCollisionModel name="m" moving="0" simulated="0" contactStiffness="2"/>)") +
           "\n</Node>";
}

TEST(RayTracePenalty, EnergyForceByHandAndDerivativesMatchFiniteDifferences) {
    for (const double depth : {0.1, 0.005})
        for (const std::string params : {"", "mu=0.4"}) {
            auto sim = test::makeSimulation(cornersInABox(1 - depth, "<EulerImplicitSolver/>", params));
            MechanicalSystem& system = test::firstSystem(*sim);
            Configuration q;
            DofVector v;
            system.gather(q, v);
            SurfaceContact& contact = surfaceContactOf(system);
            contact.beginStep(q, 0.01);
            DofVector f = DofVector::Zero(system.dofCount());
            const double energy = contact.energyAndForce(q, f);
            // Each bottom corner's ray runs along its diagonal into A and leaves
            // B's top after t = depth sqrt 3, the bottom centre's after t = depth.
            const double k = 400, p0 = 0.01 + depth * std::sqrt(3.0), pc = 0.01 + depth;
            const double penalty = 4 * 0.5 * k * p0 * p0 + 0.5 * k * pc * pc;
            // mu lambda f0(0) per pair, lambda = k p0, eps = 1e-3 h = 1e-5 m
            const double friction = params.empty() ? 0.0 : 0.4 * k * (4 * p0 + pc) * 1e-5 / 3;
            std::printf("corners %.3f m deep (%s): energy %.15f J (by hand %.15f), force on corner 0 %.15f %.15f "
                        "%.15f N\n",
                        depth, params.empty() ? "no friction" : params.c_str(), energy, penalty + friction, f[0], f[1],
                        f[2]);
            EXPECT_NEAR(energy, penalty + friction, 1e-12);
            EXPECT_NEAR(f[3 * 8 + 2], k * pc, 1e-11); // the bottom centre, straight up
            // Along the ray (1, 1, 1)/sqrt 3, out of B.
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(f[c], k * p0 / std::sqrt(3.0), 1e-11);
            test::expectDerivativesMatch(contact, system, q, 1e-3, {.step = 1e-7, .tolerance = 1e-5}, 5);
            if (!params.empty()) // sticking: below eps = 1e-5 m
                test::expectDerivativesMatch(contact, system, q, 2e-6, {.step = 1e-9, .tolerance = 1e-4}, 5);
        }
}

/// The fanned rigid box A (100 g, translating only) with its bottom face
/// 0.1 m inside B (its four corners and its centre), under gravity. Its
/// rotations are fixed: the penalty's frozen normals push the corners
/// inward, a compression under which a free box's tilt is unstable (it
/// tumbles out). contactStiffness 1 each: k = 1 / 0.01 = 100 N/m per pair.
std::string rigidBoxInABox() {
    const auto a = fannedBox({-0.2, -0.25, -0.35}, {0.2, 0.25, 0.35});
    return R"(<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <CollisionPipeline name="pipeline"/> <BruteForceBroadPhase/> <RayTraceNarrowPhase/>
  <NewProximityIntersection alarmDistance="0.02" contactDistance="0.01"/>
  <CollisionResponse response="PenalityContactForceField"/>
  <Node name="a">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" template="Rigid3" position="0.4 0.55 1.25  0 0 0 1"/>
    <UniformMass vertexMass="0.1 0.1 0.003 0 0 0 0.003 0 0 0 0.003"/>
    <PartialFixedProjectiveConstraint indices="0" fixedDirections="0 0 0 1 1 1"/>
    <Node name="surface">
      <MechanicalObject name="corners" position=")" +
           a.first + R"("/>
      <MeshTopology triangles=")" +
           a.second + R"("/>
      <TriangleOctreeCollisionModel contactStiffness="1"/>
      <RigidMapping/>
    </Node>
  </Node>
  )" +
           boxNode("b", {-1, -1, -1}, {1, 1, 1},
                   R"(<TriangleOctreeCollisionModel moving="0" simulated="0" contactStiffness="1"/>)") +
           "\n</Node>";
}

double lowestCorner(Simulation& sim) {
    double lowest = 10;
    for (const Vec3& p : test::componentAt<MechanicalState>(sim, "/root/a/surface/corners").centers())
        lowest = std::min(lowest, p.z());
    return lowest;
}

TEST(RayTracePenalty, RigidBoxIsPushedOutAndRestsOnTheBarrier) {
    auto sim = test::makeSimulation(rigidBoxInABox());
    int out = -1;
    double highest = 0;
    for (int s = 1; s <= 400; ++s) {
        sim->step();
        const double z = lowestCorner(*sim);
        highest = std::max(highest, z);
        if (s <= 3 || s % 50 == 0)
            std::printf("step %3d: lowest vertex at z = %.9f m\n", s, z);
        if (out < 0 && z > 1)
            out = s;
        if (out > 0) { // once out, the barrier keeps it out
            EXPECT_GT(z, 1) << "step " << s;
        }
    }
    std::vector<double> velocity(6);
    test::componentAt<MechanicalState>(*sim, "/root/a/dofs").writeVelocities(velocity.data());
    const double speed = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(velocity.data()).norm();
    const double gap = lowestCorner(*sim) - 1;
    std::printf("out of B after %d steps, highest lowest corner %.6f m; after 4 s: gap %.6e m, speed %.2e\n", out,
                highest, gap, speed);
    EXPECT_GT(out, 0);
    EXPECT_LE(out, 2);
    // At rest on the barrier: 8 pairs at the gap d (the 5 bottom vertices over
    // B's top triangles, 3 bottom edges over its diagonal), each pushing
    // k (d_c - d) d_c / d, k = 1 / 0.01: 8 k d_c (d_c - d) / d = m g.
    const double expected = 8 * 100 * 1e-4 / (0.1 * 9.81 + 8 * 100 * 1e-2);
    std::printf("resting gap %.9e m, by hand %.9e m\n", gap, expected);
    EXPECT_NEAR(gap, expected, 1e-8);
    EXPECT_LT(speed, 1e-5);
}

TEST(RayTracePenalty, StaticSolverIsALocatedError) {
    try {
        auto sim = test::makeSimulation(cornersInABox(0.9, "<StaticSolver/>", ""));
        sim->step();
        FAIL() << "ray-traced penalty contact under StaticSolver was accepted";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        std::printf("%s\n", what.c_str());
        EXPECT_NE(what.find("/root/a/m"), std::string::npos);
        EXPECT_NE(what.find("RayTraceNarrowPhase's deep vertices"), std::string::npos);
        EXPECT_NE(what.find("StaticSolver"), std::string::npos);
    }
}

} // namespace
} // namespace flexgraph
