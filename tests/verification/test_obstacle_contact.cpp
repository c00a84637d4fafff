// ObstacleContactForceField against references: finite differences of its
// energy near the cylinder's side, caps and rim (analytic path, Vec3 and
// Rigid3, with edge samples), on Bullet shapes; a point mass resting on the
// cylinder's top cap sits at penetration m g / k; the contact report.

#include <cmath>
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
                              << r.stiffnessError << ", asymmetry " << r.symmetryError << "; worst " << r.worst;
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
