// RuleBasedContactManager (components/collision/RuleBasedContactManager.cpp):
// the response chosen per pair of collision models by SOFA's ordered rules.
// Three bodies on one static floor (group 0), under FreeMotionAnimationLoop,
// gravity tilted by 30 degrees (the floor is an incline):
//   P  a 0.1 kg point, group 1, rule "1 0 PenalityContactForceField": it
//      rests in the penalty band with a normal force k (d_c - d) d_c / d
//      equal to m g cos 30 (1 %), and slides without friction, at g sin 30
//      (the manager's own response has mu = 0.7);
//   L  a 1 kg rigid block, group 2, rule "* 0 FrictionContactConstraint?mu=0.3":
//      Lagrangian contact with the rule's mu, sliding at Coulomb's
//      g (sin 30 - 0.3 cos 30), held at the contact distance;
//   N  the same block, group 3, rule "3 * nullptr" (written before "* 0",
//      which also matches: the first rule wins): no contact, it falls
//      through the floor as backward Euler's free fall.
// Without the last two rules, L and N take the manager's own response.
// Malformed rules are located errors.

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "components/collision/CollisionPipeline.h"
#include "framework/core/Error.h"
#include "framework/mechanics/MechanicalState.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double g = 9.81;
constexpr double incline = std::numbers::pi / 6;
constexpr double h = 0.01;
constexpr double contactDistance = 0.001;
constexpr double pointMass = 0.1;
// SOFA's pair stiffness k_A k_B / (d_c + thickness), contactStiffness 10 each.
constexpr double pairStiffness = 10.0 * 10.0 / contactDistance;

const std::string threeBodyRules = "1 0 PenalityContactForceField  3 * nullptr  * 0 FrictionContactConstraint?mu=0.3";

/// A 10 cm, 1 kg rigid block with its four bottom corners mapped, resting
/// at the contact distance, at y.
std::string rigidBlock(const std::string& name, double y, int group) {
    return R"(
  <Node name=")" +
           name + R"(">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" template="Rigid3" position="0 )" +
           std::to_string(y) + R"( 0.051  0 0 0 1"/>
    <UniformMass vertexMass="1 1 0.0016667 0 0 0 0.0016667 0 0 0 0.0016667"/>
    <UncoupledConstraintCorrection/>
    <Node name="corners">
      <MechanicalObject name="points" position="-0.05 -0.05 -0.05  0.05 -0.05 -0.05  -0.05 0.05 -0.05
        0.05 0.05 -0.05"/>
      <PointCollisionModel group=")" +
           std::to_string(group) + R"("/>
      <RigidMapping/>
    </Node>
  </Node>)";
}

std::string threeBodies(const std::string& managerAttributes) {
    const std::string gravity = std::to_string(g * std::sin(incline)) + " 0 " + std::to_string(-g * std::cos(incline));
    return R"(<Node name="root" dt="0.01" gravity=")" + gravity + R"(">
  <FreeMotionAnimationLoop/>
  <BlockGaussSeidelConstraintSolver maxIterations="5000" tolerance="1e-13"/>
  <CollisionPipeline name="pipeline"/> <BruteForceBroadPhase/> <BVHNarrowPhase/>
  <MinProximityIntersection alarmDistance="0.01" contactDistance="0.001"/>
  <RuleBasedContactManager name="response" )" +
           managerAttributes + R"(/>
  <Node name="floor">
    <MechanicalObject position="-3 -3 0  3 -3 0  3 3 0  -3 3 0"/>
    <MeshTopology triangles="0 1 2  0 2 3"/>
    <TriangleCollisionModel name="floorModel" moving="false" simulated="false" group="0"/>
  </Node>
  <Node name="P">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" position="0 -1 0.001"/>
    <UniformMass vertexMass="0.1"/>
    <UncoupledConstraintCorrection compliance="10"/>
    <PointCollisionModel group="1"/>
  </Node>)" +
           rigidBlock("L", 1, 2) + rigidBlock("N", 0, 3) + R"(
</Node>)";
}

std::string manager(const std::string& rules) {
    return R"(response="FrictionContactConstraint" responseParams="mu=0.7" rules=")" + rules + R"(")";
}

Vec3 positionOf(Simulation& sim, const std::string& body) {
    return test::componentAt<MechanicalState>(sim, "/root/" + body + "/dofs").centers().front();
}

Vec3 velocityOf(Simulation& sim, const std::string& body) {
    const auto& dofs = test::componentAt<MechanicalState>(sim, "/root/" + body + "/dofs");
    std::vector<double> v(static_cast<std::size_t>(dofs.dofCount()));
    dofs.writeVelocities(v.data());
    return Vec3(v[0], v[1], v[2]);
}

const double coulomb = g * (std::sin(incline) - 0.3 * std::cos(incline));

TEST(RuleBasedContactManager, EachPairTakesItsRulesResponse) {
    auto sim = test::makeSimulation(threeBodies(manager(threeBodyRules)));
    const Vec3 n0 = positionOf(*sim, "N");
    const int steps = 50;
    double lowestL = 1;
    for (int s = 0; s < steps; ++s) {
        sim->step();
        for (const Vec3& c : test::componentAt<MechanicalState>(*sim, "/root/L/corners/points").centers())
            lowestL = std::min(lowestL, c.z());
    }
    // P: penalty, frictionless: the normal force from its gap is its weight's normal part.
    const Vec3 p = positionOf(*sim, "P");
    const double gap = p.z();
    const double normalForce = pairStiffness * (contactDistance - gap) * contactDistance / gap;
    const double weight = pointMass * g * std::cos(incline);
    const double slideP = velocityOf(*sim, "P").x() / (steps * h);
    // L: Lagrangian with the rule's mu.
    const double slideL = velocityOf(*sim, "L").x() / (steps * h);
    // N: no contact: backward Euler's free fall, x_n = x_0 + g h^2 n (n + 1) / 2.
    const Vec3 gravity(g * std::sin(incline), 0, -g * std::cos(incline));
    const Vec3 fall = n0 + gravity * h * h * steps * (steps + 1) / 2;
    const Vec3 n = positionOf(*sim, "N");
    std::printf("P: gap %.6e m, normal force %.6f N (m g cos 30 = %.6f N), slides at %.5f m/s^2 (g sin 30 = "
                "%.5f)\nL: slides at %.5f m/s^2 (Coulomb, mu 0.3: %.5f), lowest corner %.6e m\nN: at z = %.6f m, "
                "free fall %.6f m (difference %.2e m)\n",
                gap, normalForce, weight, slideP, g * std::sin(incline), slideL, coulomb, lowestL, n.z(), fall.z(),
                (n - fall).norm());
    EXPECT_NEAR(normalForce, weight, 0.01 * weight);
    EXPECT_GT(gap, 0.0);
    EXPECT_LT(gap, contactDistance * 0.999); // inside the penalty band, not held at d_c as a constraint would
    EXPECT_NEAR(slideP, g * std::sin(incline), 0.01 * g * std::sin(incline));
    EXPECT_NEAR(slideL, coulomb, 0.01 * coulomb);
    EXPECT_GT(lowestL, 0.0009);
    EXPECT_LT((n - fall).norm(), 1e-6); // the Newton solve's tolerance
    EXPECT_LT(n.z(), -1.0);             // through the floor

    const nlohmann::ordered_json r = test::componentAt<CollisionPipeline>(*sim, "/root/pipeline").result();
    EXPECT_EQ(r["activePairs"].get<unsigned>(), 1u); // P's point on the floor
    EXPECT_EQ(r["contacts"].get<std::size_t>(), 4u); // L's four corners
}

TEST(RuleBasedContactManager, UnmatchedPairsTakeTheManagersResponse) {
    // "default" alone is SOFA's scene's value: no rule, every pair the manager's response.
    for (const std::string& rules : {std::string("1 0 PenalityContactForceField"), std::string("default")}) {
        auto sim = test::makeSimulation(
            threeBodies(R"(response="FrictionContactConstraint" responseParams="mu=0.3" rules=")" + rules + R"(")"));
        const int steps = 30;
        for (int s = 0; s < steps; ++s)
            sim->step();
        const double slideL = velocityOf(*sim, "L").x() / (steps * h);
        const double slideN = velocityOf(*sim, "N").x() / (steps * h);
        const double zP = positionOf(*sim, "P").z();
        std::printf("rules '%s': L and N slide at %.5f and %.5f m/s^2 (Coulomb %.5f), P at z = %.6e m\n", rules.c_str(),
                    slideL, slideN, coulomb, zP);
        EXPECT_NEAR(slideL, coulomb, 0.01 * coulomb);
        EXPECT_NEAR(slideN, coulomb, 0.01 * coulomb);
        if (rules == "default") // P too is held at d_c by a constraint
            EXPECT_NEAR(zP, contactDistance, 1e-8);
        else // the penalty band
            EXPECT_LT(zP, contactDistance * 0.999);
    }
}

TEST(RuleBasedContactManager, RerunsAreBitIdentical) {
    std::vector<std::vector<Vec3>> runs;
    for (int run = 0; run < 2; ++run) {
        auto sim = test::makeSimulation(threeBodies(manager(threeBodyRules)));
        for (int s = 0; s < 10; ++s)
            sim->step();
        runs.push_back({positionOf(*sim, "P"), positionOf(*sim, "L"), positionOf(*sim, "N")});
    }
    for (std::size_t i = 0; i < runs[0].size(); ++i)
        EXPECT_EQ(runs[0][i], runs[1][i]) << "body " << i;
}

void expectError(const std::string& attributes, const std::string& part) {
    try {
        auto sim = test::makeSimulation(threeBodies(attributes));
        sim->step();
        FAIL() << "no error for " << attributes;
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(part), std::string::npos) << what;
        EXPECT_NE(what.find("test.xml:6: error: /root/response"), std::string::npos) << what;
    }
}

TEST(RuleBasedContactManager, MalformedRulesAreLocatedErrors) {
    expectError(manager("1 0 PenalityContactForceField  3 *"), "rule 2, '3 *', is incomplete");
    expectError(manager("1 0 StickContactConstraint"),
                "rules, rule 1 ('1 0 StickContactConstraint'): unknown response 'StickContactConstraint'");
    expectError(manager("1 0 FrictionContactConstraint?mu=-1"), "mu must be a number >= 0");
    expectError(manager("1 0 FrictionContactConstraint?tol=0"), "'tol=0' is not understood");
    expectError(manager("-1 0 PenalityContactForceField"), "'-1' is no group number");
    expectError(manager("floorModel 1 nullptr  flor * nullptr"), "rule 2: 'flor' names no collision model");
    expectError(manager("1 0 FrictionContactConstraint?mu=$mu$"), "uses a variable");
    expectError(manager("default") + R"( variables="mu")", "variables: SOFA's rule variables are not supported");
}

} // namespace
} // namespace flexgraph
