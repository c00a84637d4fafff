// ObstacleContactForceField against references: finite differences of its
// energy near the cylinder's side, caps and rim (analytic path, Vec3 and
// Rigid3, with edge samples), on Bullet shapes; a point mass resting on the
// cylinder's top cap sits at penetration m g / k; the contact report.

#include <cmath>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "components/contact/ObstacleContactForceField.h"
#include "components/state/MechanicalObject.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double R = 0.025, H = 0.05, rc = 1.55e-3;

/// Point at (rho, z, angle) in the frame of a cylinder along z at the origin.
Vec3 around(double rho, double z, double angle) {
    return {rho * std::cos(angle), rho * std::sin(angle), z};
}

std::string points(const std::vector<Vec3>& xs) {
    std::ostringstream s;
    s.precision(17);
    for (const Vec3& x : xs)
        s << x.x() << ' ' << x.y() << ' ' << x.z() << "  ";
    return s.str();
}

/// Contact points each within the contact radius of the side, a cap or the rim.
std::vector<Vec3> touchingPoints() {
    return {
        around(R + 0.6e-3, 0.01, 0.1),       around(R + 1.2e-3, -0.03, 2.0),       around(R - 0.4e-3, 0.0, 4.0),
        around(0.01, H + 0.7e-3, 1.0),       around(0.004, -H - 1.1e-3, 3.0),      around(0.015, H - 0.3e-3, 5.0),
        around(R + 0.5e-3, H + 0.6e-3, 0.7), around(R + 0.9e-3, -H - 0.4e-3, 2.5), around(R + 0.2e-3, H + 1.0e-3, 4.4)};
}

/// Steps of 1e-7 m: near the rim the distance field curves on the scale of
/// the distance to the edge (~0.5 mm), and the harness's default 1e-6 m step
/// then leaves truncation errors of (1e-6 / 5e-4)^2 ~ 4e-6.
void expectConsistent(const std::string& xml, double amplitude, int minContacts) {
    testing::CheckOptions options;
    options.step = 1e-7;
    auto sim = test::makeSimulation(xml);
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    const auto& contact = test::componentAt<ObstacleContact>(*sim, "/contact");
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const Configuration qp = testing::perturbed(system, q, amplitude, seed);
        EXPECT_GE(static_cast<int>(contact.measure(qp).activeContacts), minContacts) << "seed " << seed;
        const testing::DerivativeCheck r = testing::checkForceField(contact, system, qp, options);
        EXPECT_TRUE(r.passed) << "seed " << seed << ": force error " << r.forceError << ", stiffness error "
                              << r.stiffnessError << ", asymmetry " << r.symmetryError << ", combined "
                              << r.combinedError << "; worst " << r.worst;
    }
}

TEST(ObstacleContact, AnalyticCylinderDerivativesVec3) {
    expectConsistent(R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0.025" height="0.1"/>
  <MechanicalObject name="dofs" position=")" +
                         points(touchingPoints()) +
                         R"("/>
  <ObstacleContactForceField name="contact" obstacles="@/cylinder" contactRadius="1.55e-3" stiffness="2e4"/>
</Node>)",
                     2e-4, 8);
}

// Many random contact points, each within r_c of the side, a cap or the rim
// (outside and inside), in one state: 4 perturbations of 150 points.
TEST(ObstacleContact, AnalyticCylinderDerivativesManyPoints) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vec3> xs;
    while (xs.size() < 150) {
        const int region = static_cast<int>(xs.size() % 3);
        const double a = 2 * M_PI * u(rng), sign = u(rng) < 0.5 ? -1 : 1;
        const double depth = (-0.9 + 1.8 * u(rng)) * rc; // signed distance in (-0.9, 0.9) r_c
        Vec3 p;
        if (region == 0) // side
            p = around(R + depth, sign * (H - 2 * rc) * u(rng), a);
        else if (region == 1) // cap
            p = around((R - 2 * rc) * std::sqrt(u(rng)), sign * (H + depth), a);
        else { // rim: outside, 0.2 to 0.9 r_c from the edge circle (closer, its
               // curvature 1/d makes the 1e-7 m difference step too coarse)
            const double t = 0.5 * M_PI * u(rng), d = (0.2 + 0.7 * u(rng)) * rc;
            p = around(R + d * std::cos(t), sign * (H + d * std::sin(t)), a);
        }
        xs.push_back(p);
    }
    expectConsistent(R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0.025" height="0.1"/>
  <MechanicalObject name="dofs" position=")" +
                         points(xs) +
                         R"("/>
  <ObstacleContactForceField name="contact" obstacles="@/cylinder" contactRadius="1.55e-3" stiffness="2e4"/>
</Node>)",
                     2e-5, 140);
}

TEST(ObstacleContact, AnalyticCylinderDerivativesRigidWithEdgeSamples) {
    // A short chain of frames hugging the side and wrapping over the rim.
    std::ostringstream frames;
    frames.precision(17);
    const std::vector<Vec3> centres = {around(R + 1.0e-3, 0.02, 0.0), around(R + 0.8e-3, 0.035, 0.15),
                                       around(R + 0.7e-3, H + 0.5e-3, 0.3), around(R - 4e-3, H + 0.9e-3, 0.45)};
    for (const Vec3& c : centres)
        frames << c.x() << ' ' << c.y() << ' ' << c.z() << " 0 0 0.2588190451 0.9659258263  ";
    expectConsistent(R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0.025" height="0.1"/>
  <MechanicalObject template="Rigid3d" name="frames" position=")" +
                         frames.str() +
                         R"("/>
  <MeshTopology edges="0 1  1 2  2 3"/>
  <ObstacleContactForceField name="contact" obstacles="@/cylinder" contactRadius="1.55e-3" stiffness="5e3"
                             samplesPerEdge="3"/>
</Node>)",
                     2e-4, 8);
}

TEST(ObstacleContact, AnalyticCylinderDerivativesWithTriangleSamples) {
    // A tetrahedron lying on the top cap, wider than the contact radius:
    // its lower face's samples touch where its vertices do not.
    expectConsistent(R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0.025" height="0.1"/>
  <MechanicalObject name="dofs" position="-0.01 -0.008 0.0514  0.012 -0.006 0.0517  0.001 0.013 0.0511  0.002 0.0 0.07"/>
  <MeshTopology tetrahedra="0 1 2 3"/>
  <ObstacleContactForceField name="contact" obstacles="@/cylinder" contactRadius="1.55e-3" stiffness="5e3"
                             samplesPerTriangle="6"/>
</Node>)",
                     2e-4, 6);
}

TEST(ObstacleContact, TriangleRestsOnAPostThroughItsFaceSamples) {
    // A triangle of three 10 g nodes, 10 cm across, dropped centred on a
    // post 2 cm wide: no vertex and no edge is over the post, so only the
    // samples inside the face can hold it up.
    const auto finalHeight = [](unsigned perTriangle) {
        auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <EulerImplicitSolver rayleighMass="5"/> <SparseLDLSolver/>
  <BoxObstacle name="post" center="0 0 -0.05" halfExtents="0.01 0.01 0.05"/>
  <MechanicalObject name="dofs" position="-0.05 -0.03 0.003  0.05 -0.03 0.003  0 0.057 0.003"/>
  <UniformMass vertexMass="0.01"/>
  <MeshTopology triangles="0 1 2"/>
  <SpringForceField spring="0 1 1000 0 0.1  1 2 1000 0 0.1  2 0 1000 0 0.1"/>
  <ObstacleContactForceField name="contact" obstacles="@/post" contactRadius="2e-3" stiffness="1e4"
                             samplesPerTriangle=")" +
                                        std::to_string(perTriangle) + R"("/>
</Node>)");
        for (int i = 0; i < 100; ++i)
            sim->step();
        double z = 0;
        for (const Vec3& x : test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value())
            z += x.z() / 3;
        return z;
    };
    const double without = finalHeight(0), with = finalHeight(10);
    std::printf("after 1 s: mean height %.4f m with face samples, %.4f m without\n", with, without);
    EXPECT_GT(with, 0.0);     // held up by the post
    EXPECT_LT(without, -0.3); // falls past it
}

TEST(ObstacleContact, BulletShapesForcesMatchEnergy) {
    // On Bullet shapes the stiffness is Gauss-Newton (no curvature); on flat
    // faces that is exact, so the full check applies to points over faces.
    expectConsistent(R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <BoxObstacle name="table" center="0 0 -0.05" halfExtents="0.2 0.2 0.05"/>
  <ConvexHullObstacle name="block" points="0.3 0 0  0.4 0 0  0.3 0.1 0  0.3 0 0.1  0.4 0.1 0.1  0.4 0.1 0  0.3 0.1 0.1  0.4 0 0.1"/>
  <MechanicalObject name="dofs" position="0.01 0.02 0.001  -0.05 0.1 0.0005  0.35 0.05 0.1011  0.2985 0.04 0.05"/>
  <ObstacleContactForceField name="contact" obstacles="@/table @/block" contactRadius="1.55e-3" stiffness="3e4"/>
</Node>)",
                     1e-4, 4);
}

TEST(ObstacleContact, PointMassRestsOnTopCapAtMgOverK) {
    const double m = 0.05, g = 9.81, k = 2000.0;
    std::ostringstream xml;
    // Backward Euler to rest: statics would be singular sideways (a flat
    // frictionless cap gives no lateral stiffness), the mass regularises it.
    xml << R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <EulerImplicitSolver rayleighMass="5"/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0.025" height="0.1"/>
  <MechanicalObject name="dofs" position="0.003 -0.004 0.05145"/>
  <UniformMass vertexMass=")"
        << m << R"("/>
  <ObstacleContactForceField name="contact" obstacles="@/cylinder" contactRadius="1.55e-3" stiffness=")"
        << k << R"("/>
</Node>)";
    for (const char* path : {"analytic", "bullet"}) {
        std::string scene = xml.str();
        scene.insert(scene.find("stiffness="), std::string("shapePath=\"") + path + "\" ");
        auto sim = test::makeSimulation(scene);
        for (int i = 0; i < 200; ++i)
            sim->step();
        const Vec3 x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value()[0];
        const double penetration = rc - (x.z() - H);
        std::printf("%s: penetration / (m g / k) = %.9f\n", path, penetration / (m * g / k));
        EXPECT_NEAR(penetration / (m * g / k), 1.0, 0.01) << path;
        EXPECT_NEAR(x.x(), 0.003, 1e-9) << path;
        auto& contact = test::componentAt<ObstacleContact>(*sim, "/contact");
        const ContactReport r = contact.current();
        EXPECT_EQ(r.activeContacts, 1u);
        EXPECT_NEAR(r.maxPenetration, penetration, 1e-15);
    }
}

TEST(ObstacleContact, NoForceOutOfContact) {
    auto sim = test::makeSimulation(R"(
<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0.025" height="0.1"/>
  <MechanicalObject name="dofs" position="0.0266 0 0  0 0 0.0516"/>
  <ObstacleContactForceField name="contact" obstacles="@/cylinder" contactRadius="1.55e-3" stiffness="1e4"/>
</Node>)");
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    const auto& contact = test::componentAt<ObstacleContact>(*sim, "/contact");
    DofVector f = DofVector::Zero(system.dofCount());
    contact.addForce(q, f);
    EXPECT_EQ(contact.energy(q), 0.0);
    EXPECT_EQ(f.norm(), 0.0);
    EXPECT_EQ(contact.measure(q).activeContacts, 0u);
}

} // namespace
} // namespace flexgraph

namespace flexgraph {
namespace {

// A ring of n points joined by springs (ks), centre-line radius 26.05 mm,
// around the 50 mm cylinder with r_c = 1.55 mm: it must stretch to about
// 26.55 mm. At equilibrium each node's contact force k g balances the
// inward pull of its two springs, 2 T sin(pi/n) with T = ks 2 sin(pi/n) (r - r0):
//     4 ks s^2 (r - r0) = k (R + r_c - r),   s = sin(pi / n).
// On the Bullet path GJK's witness on the curved side is good to ~1e-7 m
// (normals ~1e-4), so Newton's residual stalls near 5e-5 N: that run uses a
// 1e-5 N threshold; the radius still matches to 1e-9 m.
TEST(ObstacleContact, SpringRingStretchesAroundCylinder) {
    constexpr int n = 40;
    constexpr double r0 = 0.02605, ks = 2000.0, kc = 5000.0;
    std::ostringstream xs, edges;
    xs.precision(17);
    for (int i = 0; i < n; ++i) {
        const double a = 2 * M_PI * i / n;
        xs << r0 * std::cos(a) << ' ' << r0 * std::sin(a) << " 0  ";
        edges << i << ' ' << (i + 1) % n << "  ";
    }
    const double s = std::sin(M_PI / n);
    const double expected = (4 * ks * s * s * r0 + kc * (R + rc)) / (4 * ks * s * s + kc);
    for (const char* path : {"analytic", "bullet"}) {
        std::ostringstream xml;
        xml << R"(<Node name="root" gravity="0 0 0" dt="0.01">
  <NewtonRaphsonSolver name="newton" absoluteResidualStoppingThreshold=")"
            << (std::string(path) == "bullet" ? "1e-5" : "1e-10") << R"("/>
  <EulerImplicitSolver rayleighMass="10" newtonSolver="@newton"/> <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" radius="0.025" height="0.1"/>
  <MechanicalObject name="dofs" position=")"
            << xs.str() << R"("/>
  <MeshTopology edges=")"
            << edges.str() << R"("/>
  <UniformMass totalMass="0.004"/>
  <MeshSpringForceField linesStiffness=")"
            << ks * 2 * r0 * s << R"("/>
  <ObstacleContactForceField name="contact" obstacles="@cylinder" contactRadius="1.55e-3" stiffness=")"
            << kc << R"(" shapePath=")" << path << R"("/>
</Node>)";
        auto sim = test::makeSimulation(xml.str());
        for (int i = 0; i < 300; ++i)
            sim->step();
        const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
        double worst = 0;
        for (const Vec3& p : x)
            worst = std::max(worst, std::abs(std::hypot(p.x(), p.y()) - expected));
        EXPECT_LT(worst, 1e-9) << path << ": expected radius " << expected;
        const ContactReport report = test::componentAt<ObstacleContact>(*sim, "/contact").current();
        EXPECT_EQ(report.activeContacts, static_cast<unsigned>(n)) << path;
        EXPECT_NEAR(report.maxPenetration, R + rc - expected, 1e-9) << path;
        std::printf("%s: ring radius %.9g m (expected %.9g), max penetration %.4g m\n", path,
                    std::hypot(x[0].x(), x[0].y()), expected, report.maxPenetration);
    }
}

} // namespace
} // namespace flexgraph

namespace flexgraph {
namespace {

// The example scene through the program: friction holds the stretched ring
// up on the cylinder, and summary.json reports the contacts.
TEST(ObstacleContact, RingExampleHeldByFrictionAndReported) {
    const std::string out = test::temporaryFolder("ring");
    const std::string scene = std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/examples/ring_on_cylinder.xml";
    const test::CommandResult r = test::runFlexgraph("run --quiet --steps 200 --output '" + out + "' '" + scene + "'");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string summary = test::readFile(out + "/summary.json");
    EXPECT_NE(summary.find("\"results\""), std::string::npos);
    EXPECT_NE(summary.find("\"/root/ring/contact\": {\n      \"activeContacts\": 40"), std::string::npos) << summary;
    // After 1 s the ring has crept down by less than 0.1 mm (it would fall 4.9 m freely).
    const std::size_t at = summary.find("\"/root/ring/dofs\": [");
    ASSERT_NE(at, std::string::npos);
    const std::size_t open = summary.find('[', summary.find('[', at) + 1);
    std::istringstream first(summary.substr(open + 1, 80));
    double x, y, z;
    char comma;
    first >> x >> comma >> y >> comma >> z;
    EXPECT_GT(z, 0.0499);
    EXPECT_LT(z, 0.05);
}

} // namespace
} // namespace flexgraph
