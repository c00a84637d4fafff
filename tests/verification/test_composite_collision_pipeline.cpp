// CompositeCollisionPipeline and SubCollisionPipeline
// (components/collision/CompositeCollisionPipeline.h): independent groups
// of collision models, each with its own parts.
//   sub A  a static floor F at z = 0 and a sphere S1 (radius 2 cm, 0.1 kg,
//          on a rigid frame through IdentityMapping Rigid3d -> Vec3d),
//          contact distance 1 mm;
//   sub B  a static floor G at z = -0.3 and a sphere S2 (a Vec3d point),
//          contact distance 4 mm.
// Both spheres start above F, each over one of its two triangles. S1 comes to rest on F; S2 falls through F
// (not one of its models) and rests on G. Each rests where its own
// sub-pipeline's penalty k (d_c - d) d_c / d equals its weight (1 %), with
// its own d_c. Two runs, and parallelDetection on or off, are bit-identical.
// Errors: a sub-pipeline no composite lists, one without models or parts,
// a model listed twice or by two sub-pipelines, a model outside the
// composite's node, a composite without sub-pipelines, two pipelines.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "components/collision/CompositeCollisionPipeline.h"
#include "framework/core/Error.h"
#include "framework/mechanics/MechanicalState.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double g = 9.81;
constexpr double radius = 0.02, mass = 0.1;

std::string floorNode(const std::string& name, double z) {
    const std::string zs = std::to_string(z);
    return "\n  <Node name=\"" + name + "\"> <MechanicalObject position=\"-1 -1 " + zs + "  1 -1 " + zs + "  1 1 " +
           zs + "  -1 1 " + zs + "\"/> <MeshTopology triangles=\"0 1 2  0 2 3\"/>" +
           " <TriangleCollisionModel name=\"surface\" moving=\"false\" simulated=\"false\"/> </Node>";
}

/// The scene; `composite` and `subB` replace the composite's and sub B's
/// tags (the error cases).
struct Parts {
    std::string composite = R"(<CompositeCollisionPipeline name="composite" subCollisionPipelines="@subA @subB"/>)";
    std::string subA = R"(<SubCollisionPipeline name="subA" collisionModels="@F/surface @S1/sphere/model"
      intersectionMethod="@intersectionA" broadPhaseDetection="@broad" narrowPhaseDetection="@narrow"
      contactManager="@response"/>)";
    std::string subB = R"(<SubCollisionPipeline name="subB" collisionModels="@G/surface @S2/model"
      intersectionMethod="@intersectionB" broadPhaseDetection="@broad" narrowPhaseDetection="@narrow"
      contactManager="@response"/>)";
    std::string extra;
};

std::string scene(const Parts& p = {}) {
    return R"(<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <BruteForceBroadPhase name="broad"/> <BVHNarrowPhase name="narrow"/>
  <MinProximityIntersection name="intersectionA" alarmDistance="0.002" contactDistance="0.001"/>
  <MinProximityIntersection name="intersectionB" alarmDistance="0.008" contactDistance="0.004"/>
  <CollisionResponse name="response" response="PenalityContactForceField"/>
  )" + p.subA +
           "\n  " + p.subB + "\n  " + p.composite + "\n  " + p.extra + floorNode("F", 0) + floorNode("G", -0.3) +
           R"(
  <Node name="S1">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" template="Rigid3d" position="0.3 -0.2 0.03  0 0 0 1"/>
    <UniformMass vertexMass="0.1 0.1 1e-5 0 0 0 1e-5 0 0 0 1e-5"/>
    <Node name="sphere">
      <MechanicalObject name="centre"/>
      <SphereCollisionModel name="model" radius="0.02"/>
      <IdentityMapping input="@../dofs" output="@centre"/>
    </Node>
  </Node>
  <Node name="S2">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" position="0.5 -0.3 0.03"/>
    <UniformMass vertexMass="0.1"/>
    <SphereCollisionModel name="model" radius="0.02"/>
  </Node>
</Node>)";
}

Vec3 centreOf(Simulation& sim, const std::string& body) {
    return test::componentAt<MechanicalState>(sim, "/root/" + body + "/dofs").centers().front();
}

/// The penalty's normal force at gap d (N): k (d_c - d) d_c / d, k = 10 * 10 / (d_c + r).
double penaltyForce(double gap, double contactDistance) {
    const double k = 10.0 * 10.0 / (contactDistance + radius);
    return k * (contactDistance - gap) * contactDistance / gap;
}

std::vector<Vec3> run(const std::string& xml, int steps) {
    auto sim = test::makeSimulation(xml);
    for (int s = 0; s < steps; ++s)
        sim->step();
    return {centreOf(*sim, "S1"), centreOf(*sim, "S2"),
            test::componentAt<MechanicalState>(*sim, "/root/S1/sphere/centre").centers().front()};
}

TEST(CompositeCollisionPipeline, ModelsMeetOnlyTheModelsOfTheirSubPipeline) {
    auto sim = test::makeSimulation(scene());
    double lowestS1 = 1;
    for (int s = 0; s < 100; ++s) {
        sim->step();
        lowestS1 = std::min(lowestS1, centreOf(*sim, "S1").z());
    }
    const Vec3 s1 = centreOf(*sim, "S1"), s2 = centreOf(*sim, "S2");
    const Vec3 mapped = test::componentAt<MechanicalState>(*sim, "/root/S1/sphere/centre").centers().front();
    const double gap1 = s1.z() - radius, gap2 = s2.z() + 0.3 - radius;
    const double f1 = penaltyForce(gap1, 0.001), f2 = penaltyForce(gap2, 0.004);
    std::printf("S1 (sub A, on F): z = %.7f m, gap %.5e m, penalty %.5f N (weight %.5f N), lowest %.7f m\n"
                "S2 (sub B, through F, on G): z = %.7f m, gap %.5e m, penalty %.5f N\n",
                s1.z(), gap1, f1, mass * g, lowestS1, s2.z(), gap2, f2);
    EXPECT_EQ(mapped, s1); // the sphere's centre is its frame's position
    EXPECT_GT(gap1, 0.0);
    EXPECT_LT(gap1, 0.001);
    EXPECT_GT(lowestS1 - radius, 0.0); // never touched F
    EXPECT_NEAR(f1, mass * g, 0.01 * mass * g);
    EXPECT_GT(gap2, 0.0);
    EXPECT_LT(gap2, 0.004);
    EXPECT_NEAR(f2, mass * g, 0.01 * mass * g);
    EXPECT_NEAR(s2.x(), 0.5, 1e-6); // on one floor triangle: no sideways push (to the Newton tolerance)
    EXPECT_NEAR(s1.x(), 0.3, 1e-6);

    const auto& subA = test::componentAt<SubCollisionPipeline>(*sim, "/root/subA");
    const auto& subB = test::componentAt<SubCollisionPipeline>(*sim, "/root/subB");
    EXPECT_EQ(subA.result()["activePairs"].get<unsigned>(), 1u);
    EXPECT_EQ(subB.result()["activePairs"].get<unsigned>(), 1u);
}

TEST(CompositeCollisionPipeline, RunsAreBitIdenticalWithAndWithoutParallelDetection) {
    Parts parallel;
    parallel.composite =
        R"(<CompositeCollisionPipeline name="composite" parallelDetection="true" subCollisionPipelines="@subA @subB"/>)";
    const std::vector<Vec3> first = run(scene(), 40), second = run(scene(), 40), third = run(scene(parallel), 40);
    for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(first[i], second[i]) << "point " << i;
        EXPECT_EQ(first[i], third[i]) << "point " << i;
    }
}

void expectError(const Parts& parts, const std::string& location, const std::string& part) {
    try {
        auto sim = test::makeSimulation(scene(parts));
        sim->step();
        FAIL() << "no error";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(part), std::string::npos) << what;
        EXPECT_NE(what.find(location), std::string::npos) << what;
    }
}

TEST(CompositeCollisionPipeline, BadSetupsAreLocatedErrors) {
    Parts p;
    p.composite = R"(<CompositeCollisionPipeline name="composite" subCollisionPipelines="@subA"/>)";
    expectError(p, "test.xml:9: error: /root/subB",
                "no CompositeCollisionPipeline lists this SubCollisionPipeline in its subCollisionPipelines");

    p = {};
    p.subB = R"(<SubCollisionPipeline name="subB" intersectionMethod="@intersectionB" broadPhaseDetection="@broad"
      narrowPhaseDetection="@narrow" contactManager="@response"/>)";
    expectError(p, "test.xml:9: error: /root/subB", "needs collisionModels=");

    p = {};
    p.subB = R"(<SubCollisionPipeline name="subB" collisionModels="@G/surface @S2/model" broadPhaseDetection="@broad"
      narrowPhaseDetection="@narrow" contactManager="@response"/>)";
    expectError(p, "test.xml:9: error: /root/subB", "needs intersectionMethod=");

    p = {};
    p.subB = R"(<SubCollisionPipeline name="subB" collisionModels="@G/surface @S2/model @S1/sphere/model"
      intersectionMethod="@intersectionB" broadPhaseDetection="@broad" narrowPhaseDetection="@narrow"
      contactManager="@response"/>)";
    expectError(p, "test.xml:12: error: /root/composite",
                "/root/S1/sphere/model is listed by two sub-pipelines, /root/subA and /root/subB");

    p = {};
    p.subB = R"(<SubCollisionPipeline name="subB" collisionModels="@G/surface @S2/model @G/surface"
      intersectionMethod="@intersectionB" broadPhaseDetection="@broad" narrowPhaseDetection="@narrow"
      contactManager="@response"/>)";
    expectError(p, "test.xml:9: error: /root/subB", "collisionModels lists /root/G/surface twice");

    p = {};
    p.subB = R"(<SubCollisionPipeline name="subB" collisionModels="@G/surface @S2/dofs"
      intersectionMethod="@intersectionB" broadPhaseDetection="@broad" narrowPhaseDetection="@narrow"
      contactManager="@response"/>)";
    expectError(p, "test.xml:9: error: /root/subB", "not of type CollisionModel");

    p = {};
    p.composite = R"(<CompositeCollisionPipeline name="composite"/>)";
    expectError(p, "test.xml:12: error: /root/composite", "needs subCollisionPipelines=");

    p = {};
    p.extra = R"(<CollisionPipeline name="plain"/>)";
    expectError(p, "error: /root/F/surface",
                "two collision pipelines hold this model, /root/plain and /root/composite");

    // The composite in S1's node: the floors are outside it.
    p = {};
    p.composite = "";
    std::string xml = scene(p);
    const std::string at = R"(<Node name="S1">)";
    xml.insert(xml.find(at) + at.size(),
               R"(<CompositeCollisionPipeline name="composite" subCollisionPipelines="@../subA @../subB"/>)");
    try {
        auto sim = test::makeSimulation(xml);
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("/root/subA lists /root/F/surface, which is not in node /root/S1 or "
                                             "below it"),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace flexgraph
