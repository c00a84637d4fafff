// SOFA's contacts of penetrated primitives (components/collision/DeepContacts.h):
//   point in tetrahedron  the depth and contact point of SOFA's
//                         TetrahedronDiscreteIntersection against values
//                         computed by hand on the unit tetrahedron; a rigid
//                         plate of points with normals dropped onto a soft
//                         tetrahedral block (TetrahedronCollisionModel,
//                         DiscreteIntersection, FrictionContactConstraint)
//                         is pushed out and rests at its surface, its weight
//                         carried by the multipliers; under
//                         MinProximityIntersection there is no contact (and
//                         a notice says so); under the penalty response
//                         (SOFA's quadratic penalty frozen at each step
//                         start) the force field passes the finite-difference
//                         harness and the plate rests at the depth where
//                         sum k l = m g; StaticSolver is refused;
//   ray trace             SOFA's RayTraceNarrowPhase: a box's corner pushed
//                         into another box is found on the right triangle,
//                         at the depth computed by hand (its penalty
//                         response: test_raytrace_penalty.cpp).

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "components/collision/CollisionPipeline.h"
#include "components/collision/DeepContacts.h"
#include "components/collision/SurfaceContact.h"
#include "framework/core/BaseData.h"
#include "framework/core/Data.h"
#include "framework/core/Error.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/BoundarySurface.h"

#include "support/ClosedBox.h"
#include "support/DerivativeChecks.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

using namespace collision;

constexpr double g = 9.81;

// ---------------------------------------------------------------------------
// The kernels, by hand

const Vec3 o(0, 0, 0), ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);

TEST(PointInTetrahedron, DepthAndContactPointByHand) {
    TetrahedronHit hit;
    // Straight down to the face z = 0: depth 0.1, X = (0.2, 0.2, 0).
    ASSERT_TRUE(pointInTetrahedron({0.2, 0.2, 0.1}, ez, o, ex, ey, ez, hit));
    EXPECT_NEAR(hit.depth, 0.1, 1e-15);
    EXPECT_LT((hit.contact - Vec3(0.2, 0.2, 0)).norm(), 1e-15);
    EXPECT_LT((hit.weights - Eigen::Vector4d(0.6, 0.2, 0.2, 0)).norm(), 1e-15);
    // Along -(1, 1, 1)/sqrt 3 from (0.1, 0.2, 0.3): x reaches 0 first, after
    // 0.1 sqrt 3; X = (0, 0.1, 0.2).
    const Vec3 diagonal = Vec3(1, 1, 1).normalized();
    ASSERT_TRUE(pointInTetrahedron({0.1, 0.2, 0.3}, diagonal, o, ex, ey, ez, hit));
    EXPECT_NEAR(hit.depth, 0.1 * std::sqrt(3.0), 1e-15);
    EXPECT_LT((hit.contact - Vec3(0, 0.1, 0.2)).norm(), 1e-15);
    EXPECT_LT((hit.weights - Eigen::Vector4d(0.7, 0, 0.1, 0.2)).norm(), 1e-15);
    // Along +(1, 1, 1)/sqrt 3: the slanted face x + y + z = 1, 0.4 / 3 further
    // on each axis.
    ASSERT_TRUE(pointInTetrahedron({0.1, 0.2, 0.3}, -diagonal, o, ex, ey, ez, hit));
    EXPECT_NEAR(hit.depth, 0.4 / std::sqrt(3.0), 1e-15);
    EXPECT_LT((hit.contact - Vec3(0.1 + 0.4 / 3, 0.2 + 0.4 / 3, 0.3 + 0.4 / 3)).norm(), 1e-15);
    EXPECT_NEAR(hit.weights[0], 0, 1e-15);
    // Outside (x + y + z > 1), and a flat tetrahedron: no contact.
    EXPECT_FALSE(pointInTetrahedron({0.5, 0.5, 0.1}, ez, o, ex, ey, ez, hit));
    EXPECT_FALSE(pointInTetrahedron({0.2, 0.2, 0}, ez, o, ex, ey, Vec3(1, 1, 0), hit));
    std::printf("unit tetrahedron: depths %.17g, %.17g, %.17g\n", 0.1, 0.1 * std::sqrt(3.0), 0.4 / std::sqrt(3.0));
}

TEST(RayTriangle, HitParametersByHand) {
    double t = 0, u = 0, v = 0;
    ASSERT_TRUE(rayTriangle({0.2, 0.3, 1}, -ez, o, ex, ey, t, u, v));
    EXPECT_NEAR(t, 1, 1e-15);
    EXPECT_NEAR(u, 0.2, 1e-15);
    EXPECT_NEAR(v, 0.3, 1e-15);
    EXPECT_TRUE(rayTriangle({0.2, 0.3, -1}, ez, o, ex, ey, t, u, v));  // either face
    EXPECT_FALSE(rayTriangle({0.2, 0.3, 1}, ez, o, ex, ey, t, u, v));  // behind the origin
    EXPECT_FALSE(rayTriangle({0.8, 0.3, 1}, -ez, o, ex, ey, t, u, v)); // beside it
}

// ---------------------------------------------------------------------------
// The ray trace: a box's corner inside another box

using test::boxNode;

TEST(RayTraceNarrowPhase, CornerInsideABoxIsFoundOnTheRightTriangleAtItsDepth) {
    // B = [-1, 1]^3; A = [0.2, 0.6] x [0.3, 0.8] x [0.9, 1.6] crosses B's top face z = 1.
    const std::string scene =
        R"(<Node name="root">
  <CollisionPipeline/> <BruteForceBroadPhase/> <RayTraceNarrowPhase/>
  <NewProximityIntersection alarmDistance="0.02" contactDistance="0.01"/>
  <CollisionResponse response="FrictionContactConstraint"/>
  )" + boxNode("a", {0.2, 0.3, 0.9}, {0.6, 0.8, 1.6}, R"(<TriangleOctreeCollisionModel name="m" moving="0"/>)") +
        boxNode("b", {-1, -1, -1}, {1, 1, 1}, R"(<TriangleOctreeCollisionModel name="m" moving="0"/>)") + "\n</Node>";
    auto sim = test::makeSimulation(scene);
    const auto& a = test::componentAt<CollisionModel>(*sim, "/root/a/m");
    const auto& b = test::componentAt<CollisionModel>(*sim, "/root/b/m");
    ASSERT_TRUE(a.rayTraced() && b.rayTraced());
    ModelGeometry ga(0), gb(0);
    const Configuration none;
    for (auto [m, geometry] : {std::pair{&a, &ga}, std::pair{&b, &gb}}) {
        gatherPositions(*m, none, *geometry);
        buildBoxes(*m, *geometry, 0, nullptr);
    }
    std::vector<Vec3> normals;
    std::vector<int> buffer;
    std::vector<DeepPointTriangle> aInB, bInA;
    pointNormals(a, ga.x, normals);
    // A's corner 0 is in two triangles of each of its three faces: its normal is the diagonal.
    EXPECT_LT((normals[0] - Vec3(-1, -1, -1).normalized()).norm(), 1e-15);
    findDeepPenetrations(a, ga, normals, b, gb, buffer, aInB);
    pointNormals(b, gb.x, normals);
    findDeepPenetrations(b, gb, normals, a, ga, buffer, bInA);
    // A's four bottom corners are inside B; none of B's is inside A.
    ASSERT_EQ(aInB.size(), 4u);
    EXPECT_TRUE(bInA.empty());
    // Corner 0 = (0.2, 0.3, 0.9) along (1, 1, 1)/sqrt 3 leaves B through z = 1
    // after 0.1 sqrt 3, at Q = (0.3, 0.4, 1): in B's triangle 3, (4, 6, 7) =
    // ((-1, -1, 1), (1, 1, 1), (-1, 1, 1)), with weights (0.3, 0.65, 0.05).
    const DeepPointTriangle& d = aInB.front();
    EXPECT_EQ(d.point, 0u);
    EXPECT_EQ(d.triangle, 3);
    EXPECT_NEAR(d.depth, 0.1 * std::sqrt(3.0), 1e-14);
    EXPECT_LT((d.weights - Vec3(0.3, 0.65, 0.05)).norm(), 1e-14);
    for (const DeepPointTriangle& e : aInB)
        std::printf("point %u of A in B: triangle %d, depth %.15f m, weights %.4f %.4f %.4f\n", e.point, e.triangle,
                    e.depth, e.weights[0], e.weights[1], e.weights[2]);
}

TEST(RayTraceNarrowPhase, LagrangianContactPushesAPenetratingBoxOut) {
    // A rigid box (A's shape, 100 g) whose four bottom corners start 0.1 m
    // inside the static box B, no gravity: one step of contact constraints
    // pushes them out, each along its normal to the contact distance.
    std::string corners;
    for (int k = 0; k < 8; ++k) {
        const Vec3 p((k % 4 == 1 || k % 4 == 2) ? 0.2 : -0.2, (k % 4 >= 2) ? 0.25 : -0.25, k >= 4 ? 0.35 : -0.35);
        corners += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "  ";
    }
    const std::string scene = R"(<Node name="root" dt="0.01" gravity="0 0 0">
  <FreeMotionAnimationLoop/> <BlockGaussSeidelConstraintSolver maxIterations="1000" tolerance="1e-14"/>
  <CollisionPipeline name="pipeline"/> <BruteForceBroadPhase/> <RayTraceNarrowPhase/>
  <NewProximityIntersection alarmDistance="0.02" contactDistance="0.01"/>
  <CollisionResponse response="FrictionContactConstraint" responseParams="mu=0"/>
  <Node name="a">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" template="Rigid3" position="0.4 0.55 1.25  0 0 0 1"/>
    <UniformMass vertexMass="0.1 0.1 0.003 0 0 0 0.003 0 0 0 0.003"/>
    <UncoupledConstraintCorrection/>
    <Node name="surface">
      <MechanicalObject name="corners" position=")" +
                              corners + R"("/>
      <MeshTopology triangles="0 2 1  0 3 2  4 5 6  4 6 7  0 1 5  0 5 4  3 7 6  3 6 2  0 4 7  0 7 3  1 2 6  1 6 5"/>
      <TriangleOctreeCollisionModel/>
      <RigidMapping/>
    </Node>
  </Node>
  )" + boxNode("b", {-1, -1, -1}, {1, 1, 1}, R"(<TriangleOctreeCollisionModel moving="0" simulated="0"/>)") +
                              "\n</Node>";
    auto sim = test::makeSimulation(scene);
    sim->step();
    const std::size_t contacts = test::componentAt<CollisionPipeline>(*sim, "/root/pipeline").result()["contacts"];
    const std::vector<Vec3> x = test::componentAt<MechanicalState>(*sim, "/root/a/surface/corners").centers();
    double lowest = 10;
    for (const Vec3& p : x)
        lowest = std::min(lowest, p.z());
    std::printf("ray-traced box: %zu contacts at the step start, lowest corner after the step at z = %.6f m\n",
                contacts, lowest);
    EXPECT_EQ(contacts, 4u); // the four bottom corners, deep; their proximity pairs are dropped
    EXPECT_GT(lowest, 1.0);  // out of B
}

// ---------------------------------------------------------------------------
// A rigid plate of points dropped onto a soft tetrahedral block

/// The block: 10 x 10 x 4 cm, 4 x 4 x 2 hexahedra cut into tetrahedra, its
/// bottom layer fixed, its top at z = 0.
std::string softBlock(const std::string& model) {
    std::string bottom;
    for (int i = 0; i < 25; ++i)
        bottom += std::to_string(i) + " ";
    return R"(
  <Node name="block">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <RegularGridTopology name="grid" n="5 5 3" min="-0.05 -0.05 -0.04" max="0.05 0.05 0"/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position"/>
    <UniformMass totalMass="0.4"/>
    <TetrahedronFEMForceField youngModulus="1e5" poissonRatio="0.3" topology="@tets"/>
    <FixedProjectiveConstraint indices=")" +
           bottom + R"("/>
    )" + model +
           R"(
    <LinearSolverConstraintCorrection/>
  </Node>)";
}

/// A 3 x 3 cm rigid plate of 100 g whose underside is a 4 x 4 grid of points
/// 1 cm below its centre, with their downward triangles: every point's normal
/// is -z. The centre starts at z = 0.0105: the points 0.5 mm above the block.
std::string pointPlate() {
    std::string position, triangles;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            position += std::to_string(-0.015 + 0.01 * i) + " " + std::to_string(-0.015 + 0.01 * j) + " -0.01  ";
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            const int k = i + 4 * j;
            triangles += std::to_string(k) + " " + std::to_string(k + 5) + " " + std::to_string(k + 1) + "  " +
                         std::to_string(k) + " " + std::to_string(k + 4) + " " + std::to_string(k + 5) + "  ";
        }
    return R"(
  <Node name="plate">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" template="Rigid3" position="0 0 0.0105  0 0 0 1"/>
    <UniformMass vertexMass="0.1 0.1 1.5e-5 0 0 0 1.5e-5 0 0 0 1.5e-5"/>
    <UncoupledConstraintCorrection/>
    <Node name="points">
      <MeshTopology triangles=")" +
           triangles + R"("/>
      <MechanicalObject name="points" position=")" +
           position + R"("/>
      <PointCollisionModel computeNormals="1"/>
      <RigidMapping/>
    </Node>
  </Node>)";
}

std::string dropScene(const std::string& intersection, const std::string& response = "FrictionContactConstraint",
                      const std::string& params = "mu=0") {
    return R"(<Node name="root" dt="0.005" gravity="0 0 -9.81">
  <FreeMotionAnimationLoop/>
  <BlockGaussSeidelConstraintSolver name="solver" maxIterations="2000" tolerance="1e-14" computeConstraintForces="1"/>
  <CollisionPipeline name="pipeline"/> <BruteForceBroadPhase/> <BVHNarrowPhase/>
  )" + intersection +
           R"(
  <CollisionResponse response=")" +
           response + R"(" responseParams=")" + params + R"("/>)" +
           softBlock(R"(<TetrahedronCollisionModel topology="@tets"/>)") + pointPlate() + "\n</Node>";
}

std::vector<double> constraintForces(Simulation& sim) {
    BaseData* field = test::findByPath(sim.root(), "/root/solver")->findField("constraintForces");
    return dynamic_cast<Data<std::vector<double>>&>(*field).value();
}

/// The depths of the plate's points below the block's top surface (m): the
/// upward ray's hit on the block's boundary, when it leaves it upward; 0
/// for a point above it.
std::vector<double> depthsBelowSurface(Simulation& sim) {
    const std::vector<Vec3> points = test::componentAt<MechanicalState>(sim, "/root/plate/points/points").centers();
    const std::vector<Vec3> x = test::componentAt<MechanicalState>(sim, "/root/block/dofs").centers();
    const auto& tets = test::componentAt<CollisionModel>(sim, "/root/block/TetrahedronCollisionModel").tetrahedra();
    const std::vector<Triangle> surface = extractBoundarySurface(tets).triangles;
    std::vector<double> depths;
    for (const Vec3& p : points) {
        double first = -1, t = 0, u = 0, v = 0;
        Vec3 normal = Vec3::Zero();
        for (const Triangle& f : surface)
            if (rayTriangle(p, ez, x[f[0]], x[f[1]], x[f[2]], t, u, v) && (first < 0 || t < first)) {
                first = t;
                normal = (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]);
            }
        depths.push_back(first > 0 && normal.z() > 0 ? first : 0.0);
    }
    return depths;
}

double deepestPoint(Simulation& sim) {
    const std::vector<double> depths = depthsBelowSurface(sim);
    return *std::max_element(depths.begin(), depths.end());
}

double plateHeight(Simulation& sim) {
    return test::componentAt<MechanicalState>(sim, "/root/plate/dofs").centers().front().z();
}

TEST(TetrahedronContact, PlateOfPointsRestsOnASoftBlockCarriedByTheMultipliers) {
    auto sim = test::makeSimulation(dropScene("<DiscreteIntersection/>"));
    const auto& pipeline = test::componentAt<CollisionPipeline>(*sim, "/root/pipeline");
    double deepestEver = 0;
    int steps = 0;
    for (; steps < 200; ++steps) { // 1 s, then 0.5 s
        sim->step();
        deepestEver = std::max(deepestEver, deepestPoint(*sim));
    }
    // Over the last 0.5 s the impulses of the multipliers (all along +z,
    // the points' normals being -z) carry the plate's weight.
    double impulse = 0, lowest = 1, highest = -1;
    const int window = 100;
    for (int s = 0; s < window; ++s) {
        sim->step();
        for (double lambda : constraintForces(*sim))
            impulse += lambda * sim->dt();
        if (s >= window - 4)
            std::printf("  step %d: plate centre z %.7f m, %zu multipliers, sum %.5f N\n", steps + s + 1,
                        plateHeight(*sim), constraintForces(*sim).size(), [&] {
                            double sum = 0;
                            for (double l : constraintForces(*sim))
                                sum += l;
                            return sum;
                        }());
        lowest = std::min(lowest, plateHeight(*sim));
        highest = std::max(highest, plateHeight(*sim));
    }
    const double meanForce = impulse / (window * sim->dt());
    const double depth = deepestPoint(*sim);
    const std::size_t contacts = pipeline.result()["contacts"].get<std::size_t>();
    std::printf("plate on the block: mean contact force %.6f N (weight %.6f N), deepest point %.3e m (at most "
                "%.3e m during the drop), plate centre z in [%.6f, %.6f] m, %zu contacts\n",
                meanForce, 0.1 * g, depth, deepestEver, lowest, highest, contacts);
    EXPECT_NEAR(meanForce, 0.1 * g, 0.01 * 0.1 * g);
    EXPECT_LT(depth, 1e-4);
    EXPECT_LT(deepestEver, 2e-3);
    EXPECT_GT(lowest, 0.0095); // the plate's points 0.5 mm below the block's top at most
    EXPECT_LT(highest, 0.0105);
    EXPECT_GT(contacts, 0u);
}

TEST(TetrahedronContact, RerunsAreBitIdentical) {
    std::vector<std::vector<Vec3>> ends;
    for (int run = 0; run < 2; ++run) {
        auto sim = test::makeSimulation(dropScene("<DiscreteIntersection/>"));
        for (int s = 0; s < 60; ++s)
            sim->step();
        ends.push_back(test::componentAt<MechanicalState>(*sim, "/root/block/dofs").centers());
        ends.back().push_back(test::componentAt<MechanicalState>(*sim, "/root/plate/dofs").centers().front());
    }
    ASSERT_EQ(ends[0].size(), ends[1].size());
    for (std::size_t i = 0; i < ends[0].size(); ++i)
        EXPECT_EQ(ends[0][i], ends[1][i]) << "point " << i;
}

TEST(TetrahedronContact, NoContactUnderProximityIntersection) {
    auto sim =
        test::makeSimulation(dropScene(R"(<MinProximityIntersection alarmDistance="0.002" contactDistance="0.001"/>)"));
    bool noticed = false;
    for (const Diagnostic& d : sim->notices())
        noticed = noticed || (d.componentPath == "/root/block/TetrahedronCollisionModel" &&
                              d.message.find("no intersector for tetrahedra") != std::string::npos);
    EXPECT_TRUE(noticed);
    for (int s = 0; s < 40; ++s)
        sim->step();
    const auto result = test::componentAt<CollisionPipeline>(*sim, "/root/pipeline").result();
    const std::size_t contacts = result.contains("contacts") ? result["contacts"].get<std::size_t>() : 0;
    // The plate falls through the block as through air: z0 - g t (t + h) / 2 for backward Euler.
    const double t = 40 * sim->dt();
    const double expected = 0.0105 - 0.5 * g * t * (t + sim->dt());
    std::printf("under MinProximityIntersection: %zu contacts, plate centre at %.6f m (free fall: %.6f m)\n", contacts,
                plateHeight(*sim), expected);
    EXPECT_EQ(contacts, 0u);
    EXPECT_NEAR(plateHeight(*sim), expected, 1e-9);
}

const ForceField& surfaceContactOf(MechanicalSystem& system) {
    for (const ForceField* f : system.forceFields)
        if (dynamic_cast<const SurfaceContact*>(f) != nullptr)
            return *f;
    throw std::runtime_error("no SurfaceContact in the system");
}

/// Three points of a small triangle (normal +z) 0.1 m inside the unit
/// tetrahedron, above its face z = 0; contactStiffness 10 each: k = 100 N/m.
std::string pointsInATetrahedron(const std::string& responseParams) {
    return R"(<Node name="root" gravity="0 0 0">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <CollisionPipeline contactHessian="exact"/> <BruteForceBroadPhase/> <BVHNarrowPhase/> <DiscreteIntersection/>
  <CollisionResponse response="PenalityContactForceField" responseParams=")" +
           responseParams + R"("/>
  <Node name="volume">
    <MechanicalObject position="0 0 0  1 0 0  0 1 0  0 0 1"/> <UniformMass totalMass="1"/>
    <MeshTopology tetrahedra="0 1 2 3"/>
    <TetrahedronCollisionModel/>
  </Node>
  <Node name="points">
    <MechanicalObject position="0.2 0.2 0.1  0.3 0.2 0.1  0.2 0.3 0.1"/> <UniformMass totalMass="1"/>
    <MeshTopology triangles="0 1 2"/>
    <PointCollisionModel computeNormals="1"/>
  </Node>
</Node>)";
}

TEST(TetrahedronPenalty, DerivativesMatchFiniteDifferences) {
    for (const std::string params : {"", "mu=0.4"}) {
        auto sim = test::makeSimulation(pointsInATetrahedron(params));
        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration q;
        DofVector v;
        system.gather(q, v);
        auto& contact = const_cast<SurfaceContact&>(dynamic_cast<const SurfaceContact&>(surfaceContactOf(system)));
        contact.beginStep(q, 0.01); // anchors the three points, depth 0.1 m each
        DofVector f = DofVector::Zero(system.dofCount());
        const double energy = contact.energyAndForce(q, f);
        // E = 3 k/2 l^2 = 1.5 J; each point pushed down (along -n) by k l = 10 N.
        std::printf("three points 0.1 m deep (%s): energy %.15f J, force on point 0 %.15f N\n",
                    params.empty() ? "no friction" : params.c_str(), energy, f[3 * 4 + 2]);
        const double friction = params.empty() ? 0.0 : 3 * 0.4 * 10 * 1e-5 / 3; // mu lambda f0(0), eps = 1e-5 m
        EXPECT_NEAR(energy, 1.5 + friction, 1e-12);
        EXPECT_NEAR(f[3 * 4 + 2], -10, 1e-12);
        test::expectDerivativesMatch(contact, system, q, 0.01, {.step = 1e-7, .tolerance = 1e-5}, 5);
        if (!params.empty()) // sticking: below eps = 1e-5 m
            test::expectDerivativesMatch(contact, system, q, 2e-6, {.step = 1e-9, .tolerance = 1e-4}, 5);
    }
}

TEST(TetrahedronPenalty, PlateOfPointsRestsOnASoftBlock) {
    // Friction (mu = 0.5) holds the plate where the soft block's uneven sag tilts it.
    auto sim = test::makeSimulation(dropScene("<DiscreteIntersection/>", "PenalityContactForceField", "mu=0.5"));
    for (int s = 0; s < 300; ++s) // 1.5 s
        sim->step();
    // At rest sum k l_i = m g, k = 10 x 10 N/m (SOFA's k_A k_B, the proximities being 0).
    const std::vector<double> depths = depthsBelowSurface(*sim);
    double force = 0;
    int touching = 0;
    for (double l : depths) {
        force += 100 * l;
        touching += l > 0 ? 1 : 0;
    }
    std::vector<double> velocity(6);
    test::componentAt<MechanicalState>(*sim, "/root/plate/dofs").writeVelocities(velocity.data());
    const Vec3 v(velocity[0], velocity[1], velocity[2]);
    std::printf("penalty: %d points in the block, depths %.4e .. %.4e m, sum k l = %.6f N (weight %.6f N), plate "
                "velocity %.2e %.2e %.2e m/s\n",
                touching, *std::min_element(depths.begin(), depths.end()),
                *std::max_element(depths.begin(), depths.end()), force, 0.1 * g, v.x(), v.y(), v.z());
    EXPECT_EQ(touching, 16);
    EXPECT_NEAR(force, 0.1 * g, 0.01 * 0.1 * g);
    EXPECT_LT(v.norm(), 1e-4);
}

TEST(TetrahedronPenalty, StaticSolverIsALocatedError) {
    std::string xml = pointsInATetrahedron("");
    xml.replace(xml.find("<EulerImplicitSolver/>"), 22, "<StaticSolver/>");
    try {
        auto sim = test::makeSimulation(xml);
        sim->step();
        FAIL() << "tetrahedron penalty contact under StaticSolver was accepted";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        std::printf("%s\n", what.c_str());
        EXPECT_NE(what.find("StaticSolver"), std::string::npos);
    }
}

} // namespace
} // namespace flexgraph
