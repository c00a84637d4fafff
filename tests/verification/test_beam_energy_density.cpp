// BeamFEMForceField's elementEnergyDensity (J/m): energy per rest length of
// one element in its three kinds of strain (docs/beam.md, E = 1/2 s^T C s),
// at an initial state set in the scene (published at init):
//   axial stretch d          E = EA d^2 / (2 L0)
//   twist theta              E = 1/2 GJ/L0 (2 tan(theta/2))^2
//   circular arc, ends at +-theta/2 from the chord (constant curvature):
//                            E = (c1 - c2) (2 tan(theta/4))^2 = 8 EI/L0 tan^2(theta/4)
// and sum_e L0_e w_e is the force field's energy.

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double E = 4.1e6, nu = 0.49, r = 1.55e-3, L0 = 0.01;

/// The element's density at frames a = (0, 0, 0) turned by qa and b at `b` turned by qb (x y z w).
double density(const std::string& b, const std::string& qa, const std::string& qb) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="frames" template="Rigid3d" rest_position="0 0 0 0 0 0 1  0.01 0 0 0 0 0 1"
                    position="0 0 0 )" +
                                    qa + "  " + b + " " + qb + R"("/>
  <MeshTopology name="line" lines="0 1"/>
  <BeamFEMForceField name="beam" youngModulus="4.1e6" poissonRatio="0.49" radius="1.55e-3"/>
</Node>)");
    const double w = std::stod(test::findByPath(sim->root(), "/root/beam")->findField("elementEnergyDensity")->text());
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    EXPECT_NEAR(w * L0, system.forceFields.front()->energy(q), 1e-12 * w * L0);
    return w;
}

std::string quaternion(const char axis, double angle) {
    std::ostringstream s;
    s.precision(17);
    const double h = std::sin(angle / 2);
    s << (axis == 'x' ? h : 0) << " " << (axis == 'y' ? h : 0) << " " << (axis == 'z' ? h : 0) << " "
      << std::cos(angle / 2);
    return s.str();
}

TEST(BeamEnergyDensity, AxialTwistAndBendingMatchTheElementsEnergy) {
    const double A = std::numbers::pi * r * r, I = std::numbers::pi * std::pow(r, 4) / 4, G = E / (2 * (1 + nu));
    const double d = 1e-4, theta = 0.3;
    const std::string identity = "0 0 0 1";

    const double axial = density("0.0101 0 0", identity, identity);
    EXPECT_NEAR(axial, E * A * d * d / (2 * L0) / L0, 1e-9 * axial);

    const double twist = density("0.01 0 0", identity, quaternion('x', theta));
    const double t = 2 * std::tan(theta / 2);
    EXPECT_NEAR(twist, 0.5 * G * 2 * I / L0 * t * t / L0, 1e-9 * twist);

    const double bend = density("0.01 0 0", quaternion('z', theta / 2), quaternion('z', -theta / 2));
    const double expected = 8 * E * I / L0 * std::pow(std::tan(theta / 4), 2) / L0;
    EXPECT_NEAR(bend, expected, 1e-9 * expected);
    // Small angles: EI kappa^2 / 2 with kappa = theta / L0.
    EXPECT_NEAR(bend, E * I * std::pow(theta / L0, 2) / 2, 0.02 * bend);
}

} // namespace
} // namespace flexgraph
