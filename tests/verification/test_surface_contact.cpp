// Contact between deformable surfaces (components/collision): the pipeline's
// contact potential against finite differences of its own energy, and its
// guarantees in dynamics (docs/contact.md, "Surface contact"):
//   derivatives   point-triangle and edge-edge pairs of two tetrahedra's
//                 surfaces, spheres (point-point), lines against points
//                 (point-edge) and self-contact, all in the band 0 < gap < d_c;
//   resting       a soft cube dropped on a clamped soft slab comes to rest on
//                 it: no pair ever touches (gap > 0 after every step) and the
//                 penetration into the contact band stays below d_c;
//   tunnelling    a small cube shot at 20 m/s at a one-triangle-thick static
//                 plate, 0.2 m per step against a 2 mm contact band: the CCD
//                 stops it on the near side;
//   determinism   two runs of the drop give bit-identical positions;
//   rings         a ring thrown onto another at dt = 50 ms and 10 ms: no
//                 vertex of one ever inside the other (winding numbers);
//   momentum      a frictionless impact of two cubes in free flight keeps
//                 the total momentum (to round-off);
//   friction      the lagged friction's derivatives, sliding and sticking,
//                 and a cube sliding on a floor decelerates at mu g.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "components/collision/CollisionPipeline.h"
#include "components/collision/SurfaceContact.h"
#include "framework/topology/BoundarySurface.h"
#include "framework/topology/Topology.h"

#include "support/DerivativeChecks.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

/// The pipeline's parts; the derivative checks need the exact Hessian.
std::string pipelineTags(const std::string& hessian = "projected") {
    return R"(
  <CollisionPipeline name="pipeline" contactHessian=")" +
           hessian + R"("/> <BruteForceBroadPhase/> <BVHNarrowPhase/>
  <CollisionResponse response="PenalityContactForceField"/>)";
}

/// A 2 x 2 m static floor at z = 0: two triangles.
const std::string staticFloor = R"(
  <Node name="floor">
    <MechanicalObject position="-1 -1 0  1 -1 0  1 1 0  -1 1 0"/>
    <MeshTopology triangles="0 1 2  0 2 3"/>
    <TriangleCollisionModel moving="false" simulated="false" contactStiffness="30"/>
  </Node>
)";

/// The contact force field of the scene's first system.
const ForceField& contactOf(MechanicalSystem& system) {
    for (const ForceField* f : system.forceFields)
        if (dynamic_cast<const SurfaceContact*>(f) != nullptr)
            return *f;
    throw std::runtime_error("no SurfaceContact in the system");
}

/// Two tetrahedra, B tilted above A: A's top vertex and slanted face within
/// the contact band of B's bottom face and edges.
std::string twoTetrahedra(const std::string& modelA, const std::string& modelB) {
    return R"(<Node name="root" gravity="0 0 0"> <StaticSolver/> <SparseLDLSolver/>)" + pipelineTags("exact") + R"(
  <MinProximityIntersection alarmDistance="0.7" contactDistance="0.6"/>
  <Node name="a">
    <MechanicalObject position="0 0 0  1 0 0  0 1 0  0 0 1"/>
    <MeshTopology tetrahedra="0 1 2 3"/>)" +
           modelA + R"(
  </Node>
  <Node name="b">
    <MechanicalObject position="0.3 0.3 0.95  1.2 0.4 1.05  0.4 1.1 1.1  0.5 0.5 1.8"/>
    <MeshTopology tetrahedra="0 1 2 3"/>)" +
           modelB + R"(
  </Node>
</Node>)";
}

void expectContactDerivatives(const std::string& xml, unsigned minimumPairs) {
    auto sim = test::makeSimulation(xml);
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    const auto& contact = dynamic_cast<const SurfaceContact&>(contactOf(system));
    const SurfaceContactReport r = contact.measure(q);
    std::printf("%u pairs in the contact band, smallest gap %.4f m\n", r.activePairs, r.smallestGap);
    EXPECT_GE(r.activePairs, minimumPairs);
    EXPECT_GT(r.smallestGap, 0.02); // the perturbations below keep every pair apart
    test::expectDerivativesMatch(contact, system, q, 0.01, {.step = 1e-7, .tolerance = 1e-5}, 5);
}

TEST(SurfaceContactDerivatives, TrianglesPointTriangleAndEdgeEdge) {
    const std::string model = R"(<TriangleCollisionModel contactStiffness="10"/>)";
    expectContactDerivatives(twoTetrahedra(model, model), 6);
}

TEST(SurfaceContactDerivatives, SpheresPointPoint) {
    const std::string model = R"(<SphereCollisionModel radius="0.05" contactStiffness="10"/>)";
    expectContactDerivatives(twoTetrahedra(model, model), 1);
}

TEST(SurfaceContactDerivatives, PointsAgainstLines) {
    expectContactDerivatives(twoTetrahedra(R"(<PointCollisionModel contactStiffness="10" proximity="0.01"/>)",
                                           R"(<LineCollisionModel contactStiffness="20"/>)"),
                             1);
}

/// A node holding a neo-Hookean body meshed as a grid of n hexahedra split
/// into tetrahedra, from min to max (m), with `extra` components.
std::string tetrahedralBody(const std::string& name, const std::string& n, const std::string& min,
                            const std::string& max, const std::string& extra) {
    return R"(
  <Node name=")" +
           name + R"(">
    <RegularGridTopology name="grid" n=")" +
           n + R"(" min=")" + min + R"(" max=")" + max + R"("/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position"/>
    <MeshMatrixMass massDensity="1000" topology="@tets"/>
    <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet="1e5 1e6" topology="@tets"/>
    <TriangleCollisionModel topology="@tets" contactStiffness="100"/>)" +
           extra + R"(
  </Node>)";
}

// Self-contact: the two tetrahedra as one state and one model, with
// selfCollision; pairs sharing a vertex are skipped. The pairs are the 15
// of the two-model test, and 2 within the unit tetrahedron: a vertex is
// 1/sqrt(3) = 0.577 m from its opposite face, inside d_c = 0.6 m (which is
// why self-contact wants d_c below the mesh's rest distances).
TEST(SurfaceContactDerivatives, SelfContactOfOneModel) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0"> <StaticSolver/> <SparseLDLSolver/>)" +
                                    pipelineTags("exact") + R"(
  <MinProximityIntersection alarmDistance="0.7" contactDistance="0.6"/>
  <MechanicalObject position="0 0 0  1 0 0  0 1 0  0 0 1  0.3 0.3 0.95  1.2 0.4 1.05  0.4 1.1 1.1  0.5 0.5 1.8"/>
  <MeshTopology tetrahedra="0 1 2 3  4 5 6 7"/>
  <TriangleCollisionModel contactStiffness="10" selfCollision="true"/>
</Node>)");
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    const auto& contact = dynamic_cast<const SurfaceContact&>(contactOf(system));
    const SurfaceContactReport r = contact.measure(q);
    std::printf("self-contact: %u pairs in the contact band, smallest gap %.4f m\n", r.activePairs, r.smallestGap);
    EXPECT_EQ(r.activePairs, 17u);
    test::expectDerivativesMatch(contact, system, q, 0.01, {.step = 1e-7, .tolerance = 1e-5}, 5);
}

// Friction anchored at q (a step of 10 ms, eps = 1e-5 m): sliding under
// perturbations of 1 cm, sticking under perturbations of 2 um.
TEST(SurfaceContactDerivatives, FrictionSlidingAndSticking) {
    const std::string model = R"(<TriangleCollisionModel contactStiffness="10"/>)";
    std::string xml = twoTetrahedra(model, model);
    const std::string plain = R"(<CollisionResponse response="PenalityContactForceField"/>)";
    xml.replace(xml.find(plain), plain.size(),
                R"(<CollisionResponse response="PenalityContactForceField" responseParams="mu=0.4"/>)");
    auto sim = test::makeSimulation(xml);
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    auto& contact = const_cast<SurfaceContact&>(dynamic_cast<const SurfaceContact&>(contactOf(system)));
    contact.beginStep(q, 0.01);
    DofVector withFriction = DofVector::Zero(system.dofCount()), without = withFriction;
    const Configuration moved = testing::perturbed(system, q, 0.01, 7);
    contact.addForce(moved, withFriction);
    contact.setFriction(0, 1e-3);
    contact.addForce(moved, without);
    contact.setFriction(0.4, 1e-3);
    std::printf("friction force at a 1 cm perturbation: %.4f N (contact force %.4f N)\n",
                (withFriction - without).norm(), without.norm());
    EXPECT_GT((withFriction - without).norm(), 0.01 * without.norm()); // friction acts
    test::expectDerivativesMatch(contact, system, q, 0.01, {.step = 1e-7, .tolerance = 1e-5}, 5);
    test::expectDerivativesMatch(contact, system, q, 2e-6, {.step = 1e-9, .tolerance = 1e-4}, 5);
}

/// A soft cube dropped from 1 cm onto a soft slab clamped at two sides.
std::string cubeOnSlab(double dt) {
    return R"(<Node name="root" dt=")" + std::to_string(dt) + R"(" gravity="0 0 -9.81">
  <DefaultAnimationLoop/>)" +
           pipelineTags() +
           R"(
  <MinProximityIntersection alarmDistance="0.004" contactDistance="0.002"/>
  <EulerImplicitSolver rayleighMass="0.1"/> <SparseLDLSolver/>)" +
           tetrahedralBody("slab", "7 7 2", "-0.15 -0.15 -0.02", "0.15 0.15 0", R"(
    <BoxROI name="sides" box="-0.151 -0.151 -0.03 -0.149 0.151 0.01  0.149 -0.151 -0.03 0.151 0.151 0.01"
            topology="@tets"/>
    <FixedProjectiveConstraint indices="@sides.indices"/>)") +
           tetrahedralBody("cube", "4 4 4", "-0.05 -0.05 0.01", "0.05 0.05 0.11", "") + R"(
</Node>)";
}

SurfaceContactReport reportOf(Simulation& sim) {
    const nlohmann::ordered_json r = test::componentAt<CollisionPipeline>(sim, "/root/pipeline").result();
    return {r["activePairs"].get<unsigned>(), r["proximityPairs"].get<unsigned>(), r["smallestGap"].get<double>()};
}

TEST(SurfaceContactDynamics, CubeComesToRestOnSlabWithoutTouching) {
    auto sim = test::makeSimulation(cubeOnSlab(0.01));
    double smallest = 1;
    for (int step = 0; step < 60; ++step) {
        sim->step();
        const SurfaceContactReport r = reportOf(*sim);
        if (r.activePairs > 0)
            smallest = std::min(smallest, r.smallestGap);
    }
    const SurfaceContactReport r = reportOf(*sim);
    const auto& cube = test::componentAt<MechanicalState>(*sim, "/root/cube/dofs");
    std::vector<double> v(static_cast<std::size_t>(cube.dofCount()));
    cube.writeVelocities(v.data());
    double speed = 0;
    for (double c : v)
        speed = std::max(speed, std::abs(c));
    std::printf("after 0.6 s: %u pairs in contact, smallest gap %.3e m (smallest over the run %.3e m), "
                "largest cube speed %.2e m/s\n",
                r.activePairs, r.smallestGap, smallest, speed);
    EXPECT_GT(r.activePairs, 0u);
    EXPECT_GT(smallest, 0.0);    // never touching
    EXPECT_LT(smallest, 0.002);  // resting inside the contact band ...
    EXPECT_GT(smallest, 0.0015); // ... and penetrating it by far less than d_c
    EXPECT_LT(speed, 0.05);
}

TEST(SurfaceContactDynamics, RerunsAreBitIdentical) {
    std::vector<std::vector<Vec3>> runs;
    for (int run = 0; run < 2; ++run) {
        auto sim = test::makeSimulation(cubeOnSlab(0.01));
        for (int step = 0; step < 20; ++step)
            sim->step();
        runs.push_back(test::componentAt<MechanicalState>(*sim, "/root/cube/dofs").centers());
    }
    ASSERT_EQ(runs[0].size(), runs[1].size());
    for (std::size_t i = 0; i < runs[0].size(); ++i)
        EXPECT_EQ(runs[0][i], runs[1][i]) << "point " << i;
}

/// A stiff 4 cm cube of 8 lumped 10 g nodes (one hexahedron in tetrahedra),
/// from min to max (m), under its own solver, thrown at `velocity` (m/s).
std::string stiffCube(const std::string& solver, const std::string& min, const std::string& max,
                      const std::string& velocity, const std::string& contactStiffness) {
    return R"(
  <Node name="cube">
    )" + solver +
           R"( <SparseLDLSolver/>
    <RegularGridTopology name="grid" n="2 2 2" min=")" +
           min + R"(" max=")" + max + R"("/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position" velocity=")" +
           velocity + R"("/>
    <UniformMass vertexMass="0.01"/>
    <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet="1e6 1e7" topology="@tets"/>
    <TriangleCollisionModel topology="@tets" contactStiffness=")" +
           contactStiffness + R"("/>
  </Node>)";
}

TEST(SurfaceContactDynamics, FastCubeDoesNotTunnelThroughThinPlate) {
    // Backward Euler and BDF-2: both limit their start guess and their Newton steps.
    for (const std::string solver : {"<EulerImplicitSolver/>", "<BDFOdeSolver order=\"2\"/>"}) {
        auto sim = test::makeSimulation(R"(<Node name="root" dt="0.01" gravity="0 0 0">
  <DefaultAnimationLoop/>)" + pipelineTags() +
                                        R"(
  <MinProximityIntersection alarmDistance="0.002" contactDistance="0.002"/>
  <Node name="plate">
    <MechanicalObject position="-1 -1 0  1 -1 0  0 1.5 0"/>
    <MeshTopology triangles="0 1 2"/>
    <TriangleCollisionModel moving="false" simulated="false" contactStiffness="100"/>
  </Node>
)" + stiffCube(solver, "-0.02 -0.02 0.1", "0.02 0.02 0.14", "0 0 -20", "100") +
                                        R"(
</Node>)");
        double lowest = 1;
        for (int step = 0; step < 10; ++step) {
            sim->step();
            for (const Vec3& x : test::componentAt<MechanicalState>(*sim, "/root/cube/dofs").centers())
                lowest = std::min(lowest, x.z());
        }
        std::printf("%s lowest cube point over 10 steps of 0.2 m: z = %.3e m (the plate is at 0)\n", solver.c_str(),
                    lowest);
        EXPECT_GT(lowest, 0.0) << solver;
    }
}

} // namespace
} // namespace flexgraph

namespace flexgraph {
namespace {

/// A rubber ring (torus of tetrahedra, axis z) centred at height z, moving down at speed (m/s).
std::string fallingRing(const std::string& name, double z, double speed) {
    return R"(
  <Node name=")" +
           name + R"(">
    <TorusMeshGenerator name="mesh" center="0 0 )" +
           std::to_string(z) +
           R"(" axis="0 0 1" radius="0.025" crossSectionRadius="0.004" nbSlices="24" nbCircleNodes="6"/>
    <MeshTopology name="tets" position="@mesh.position" tetrahedra="@mesh.tetrahedra"/>
    <MechanicalObject name="dofs" position="@mesh.position" velocity="0 0 -)" +
           std::to_string(speed) + R"("/>
    <MeshMatrixMass massDensity="1100" topology="@tets"/>
    <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet="3e5 3e6" topology="@tets"/>
    <TriangleCollisionModel topology="@tets" contactStiffness="30"/>
  </Node>)";
}

/// The total linear momentum sum m v (kg m/s) of a state of equal point masses m.
Vec3 momentum(const MechanicalState& s, double pointMass) {
    std::vector<double> v(static_cast<std::size_t>(s.dofCount()));
    s.writeVelocities(v.data());
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < v.size(); i += 3)
        p += pointMass * Vec3(v[i], v[i + 1], v[i + 2]);
    return p;
}

/// A cube of tetrahedra with lumped point masses (UniformMass), moving at vx.
std::string flyingCube(const std::string& name, double x, double vx) {
    const std::string lo = std::to_string(x - 0.02), hi = std::to_string(x + 0.02);
    return R"(
  <Node name=")" +
           name + R"(">
    <RegularGridTopology name="grid" n="3 3 3" min=")" +
           lo + R"( -0.02 -0.02" max=")" + hi + R"( 0.02 0.02"/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position" velocity=")" +
           std::to_string(vx) + R"( 0 0"/>
    <UniformMass vertexMass="0.01"/>
    <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet="1e5 1e6" topology="@tets"/>
    <TriangleCollisionModel topology="@tets" contactStiffness="30"/>
  </Node>)";
}

// A frictionless impact in free flight: a cube at 1 m/s hits one at rest,
// slightly off centre. Contact forces come in pairs, so the total momentum
// is that of the throw before, during and after the impact.
TEST(SurfaceContactDynamics, FrictionlessImpactConservesMomentum) {
    auto sim = test::makeSimulation(R"(<Node name="root" dt="0.002" gravity="0 0 0">
  <DefaultAnimationLoop/>)" + pipelineTags() +
                                    R"(
  <MinProximityIntersection alarmDistance="0.002" contactDistance="0.001"/>
  <EulerImplicitSolver/> <SparseLDLSolver/>)" +
                                    flyingCube("a", -0.025, 1) + flyingCube("b", 0.0215, 0) + R"(
</Node>)");
    const auto& a = test::componentAt<MechanicalState>(*sim, "/root/a/dofs");
    const auto& b = test::componentAt<MechanicalState>(*sim, "/root/b/dofs");
    const Vec3 before = momentum(a, 0.01) + momentum(b, 0.01);
    double worst = 0;
    int inContact = 0;
    for (int step = 0; step < 50; ++step) {
        sim->step();
        worst = std::max(worst, (momentum(a, 0.01) + momentum(b, 0.01) - before).norm());
        inContact += reportOf(*sim).activePairs > 0 ? 1 : 0;
    }
    std::printf("momentum %.6f kg m/s; largest change over 50 steps %.2e kg m/s; %d steps end in contact; "
                "b moves at %.4f m/s\n",
                before.x(), worst, inContact, momentum(b, 0.01).x() / (0.01 * 27));
    EXPECT_GT(inContact, 0);
    EXPECT_GT(momentum(b, 0.01).x(), 0.1 * before.x()); // the struck cube moves off
    EXPECT_LT(worst, 1e-9 * before.norm());
}

/// A stiff cube sliding at 1 m/s on a static floor, with mu = 0.3.
TEST(SurfaceContactDynamics, SlidingCubeDeceleratesAtMuG) {
    auto sim = test::makeSimulation(R"(<Node name="root" dt="0.001" gravity="0 0 -9.81">
  <DefaultAnimationLoop/>
  <CollisionPipeline name="pipeline"/> <BruteForceBroadPhase/> <BVHNarrowPhase/>
  <CollisionResponse response="PenalityContactForceField" responseParams="mu=0.3"/>
  <MinProximityIntersection alarmDistance="0.002" contactDistance="0.001"/>)" +
                                    staticFloor + R"(
)" + stiffCube("<EulerImplicitSolver/>", "-0.02 -0.3 0.00101", "0.02 -0.26 0.04101", "0 1 0", "30") +
                                    R"(
</Node>)");
    const auto& cube = test::componentAt<MechanicalState>(*sim, "/root/cube/dofs");
    const auto speed = [&] {
        return momentum(cube, 0.01).y() / (0.01 * 8);
    };
    for (int step = 0; step < 50; ++step) // settle onto the floor
        sim->step();
    const double v1 = speed();
    for (int step = 0; step < 100; ++step)
        sim->step();
    const double v2 = speed();
    const double deceleration = (v1 - v2) / 0.1;
    std::printf("sliding from %.4f to %.4f m/s in 0.1 s: deceleration %.4f m/s^2 (mu g = %.4f)\n", v1, v2, deceleration,
                0.3 * 9.81);
    EXPECT_GT(v2, 0.1); // still sliding
    EXPECT_NEAR(deceleration, 0.3 * 9.81, 0.02 * 0.3 * 9.81);
}

/// How many of `points` lie inside the closed surface `triangles` of
/// `vertices`: the generalised winding number, sum of the triangles' solid
/// angles over 4 pi (van Oosterom and Strackee), is 1 inside and 0 outside.
int pointsInside(const std::vector<Vec3>& points, const std::vector<Vec3>& vertices,
                 const std::vector<Triangle>& triangles) {
    int inside = 0;
    for (const Vec3& p : points) {
        double angle = 0;
        for (const Triangle& t : triangles) {
            const Vec3 a = vertices[t[0]] - p, b = vertices[t[1]] - p, c = vertices[t[2]] - p;
            const double la = a.norm(), lb = b.norm(), lc = c.norm();
            angle += 2 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
        }
        if (angle / (4 * M_PI) > 0.5)
            ++inside;
    }
    return inside;
}

// A ring thrown at 1 m/s onto another lying on a static floor: at dt =
// 50 ms a step moves it 50 mm, six times the tube's diameter. Pushed
// together by the throw and by gravity, they end stacked: no vertex of one
// ever enters the other's tube, and no pair touches. (The impact step takes
// hundreds of Newton iterations at 50 ms: docs/contact.md, limits.)
TEST(SurfaceContactDynamics, RingsPushedTogetherNeverInterpenetrate) {
    for (const double dt : {0.05, 0.01}) {
        auto sim = test::makeSimulation(R"(<Node name="root" dt=")" + std::to_string(dt) + R"(" gravity="0 0 -9.81">
  <DefaultAnimationLoop/>)" + pipelineTags() +
                                        R"(
  <MinProximityIntersection alarmDistance="0.002" contactDistance="0.001"/>)" +
                                        staticFloor + R"(
  <Node name="rings">
    <EulerImplicitSolver/> <SparseLDLSolver/> <NewtonRaphsonSolver maxNbIterationsNewton="1000"/>)" +
                                        fallingRing("left", 0.0051, 0) + fallingRing("right", 0.02, 1) + R"(
  </Node>
</Node>)");
        const auto& left = test::componentAt<MechanicalState>(*sim, "/root/rings/left/dofs");
        const auto& right = test::componentAt<MechanicalState>(*sim, "/root/rings/right/dofs");
        const std::vector<Triangle> surface =
            extractBoundarySurface(test::componentAt<Topology>(*sim, "/root/rings/left/tets").tetrahedra()).triangles;
        double smallestGap = 1;
        int met = 0;
        const int steps = static_cast<int>(std::lround(0.1 / dt));
        for (int step = 0; step < steps; ++step) {
            sim->step();
            const SurfaceContactReport r = reportOf(*sim);
            if (r.activePairs > 0) {
                smallestGap = std::min(smallestGap, r.smallestGap);
                ++met;
            }
            const std::vector<Vec3> xl = left.centers(), xr = right.centers();
            ASSERT_EQ(pointsInside(xr, xl, surface) + pointsInside(xl, xr, surface), 0)
                << "dt " << dt << ": a ring's vertex is inside the other after step " << step;
        }
        std::printf("dt %.3f s: %d of %d steps end in contact, smallest gap %.3e m, no vertex inside the other "
                    "ring\n",
                    dt, met, steps, smallestGap);
        EXPECT_GT(met, 0); // they did meet
        EXPECT_GT(smallestGap, 0.0);
    }
}

} // namespace
} // namespace flexgraph
