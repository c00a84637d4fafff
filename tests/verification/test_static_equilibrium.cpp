// A chain of springs under gravity, solved with StaticSolver, against the
// closed-form equilibrium: spring i carries the weight of the n - i + 1
// masses below it, so it stretches by (n - i + 1) m g / k.

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr int masses = 8;
constexpr double mass = 0.25, stiffness = 400.0, restLength = 0.1, gravity = 9.81;

/// The chain hangs from point 0 along -z. `start` places the free points.
std::string chainScene(const std::string& start, const std::string& solverAttributes) {
    std::ostringstream s;
    s << R"(<Node name="root" gravity="0 0 -9.81">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="100" absoluteResidualStoppingThreshold="1e-13"
                       relativeInitialStoppingThreshold="1e-14"/>
  <StaticSolver newtonSolver="@newton" )"
      << solverAttributes << R"(/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position=")";
    for (int i = 0; i <= masses; ++i)
        s << (start == "vertical" ? "0 0 " + std::to_string(-i * restLength) : std::to_string(i * restLength) + " 0 0")
          << "  ";
    s << R"("/>
  <UniformMass vertexMass=")"
      << mass << R"("/>
  <FixedProjectiveConstraint indices="0"/>
  <SpringForceField stiffness=")"
      << stiffness << R"(" damping="0" lengths=")" << restLength << R"(" indices1=")";
    for (int i = 0; i < masses; ++i)
        s << i << ' ';
    s << R"(" indices2=")";
    for (int i = 1; i <= masses; ++i)
        s << i << ' ';
    s << R"("/>
</Node>)";
    return s.str();
}

/// z of point i at equilibrium.
double analyticHeight(int i) {
    double z = 0;
    for (int j = 1; j <= i; ++j)
        z -= restLength + (masses - j + 1) * mass * gravity / stiffness;
    return z;
}

void expectAnalyticEquilibrium(Simulation& sim) {
    const auto& dofs = test::componentAt<MechanicalObject3>(sim, "/dofs");
    const auto& x = dofs.d_position.value();
    for (int i = 1; i <= masses; ++i) {
        const double expected = analyticHeight(i);
        EXPECT_NEAR(x[i].z(), expected, 1e-9 * std::abs(expected)) << "point " << i;
        EXPECT_NEAR(x[i].x(), 0.0, 1e-9 * std::abs(expected)) << "point " << i;
        EXPECT_NEAR(x[i].y(), 0.0, 1e-12);
    }
}

TEST(StaticEquilibrium, SpringChainFromRestMatchesClosedForm) {
    auto sim = test::makeSimulation(chainScene("vertical", ""));
    sim->step();
    expectAnalyticEquilibrium(*sim);
    // A linear problem along the chain: Newton needs one step, then one to confirm.
    EXPECT_LE(sim->statistics().newtonIterations, 2);
}

// The chain starts horizontal, a quarter turn from equilibrium, with zero
// transverse stiffness: Newton must regularise, search and still converge.
TEST(StaticEquilibrium, SpringChainFromHorizontalMatchesClosedForm) {
    auto sim = test::makeSimulation(chainScene("horizontal", ""));
    sim->step();
    expectAnalyticEquilibrium(*sim);
    EXPECT_LE(sim->statistics().newtonIterations, 100);
}

// The same with CHOLMOD (which needs positive definite matrices) and CG.
TEST(StaticEquilibrium, SpringChainWithEachLinearSolver) {
    for (const std::string solver :
         {"CholmodSolver", "CGLinearSolver iterations=\"500\" tolerance=\"1e-14\" threshold=\"1e-300\""}) {
        std::string xml = chainScene("horizontal", "");
        xml.replace(xml.find("SparseLDLSolver"), 15, solver);
        auto sim = test::makeSimulation(xml);
        sim->step();
        SCOPED_TRACE(solver);
        expectAnalyticEquilibrium(*sim);
    }
}

// A pre-tensioned string (rest length 0.9 m over a 1 m half-span) pinned at
// both ends and pulled sideways at its middle by 200 N, twenty times its
// tension. With three Newton iterations allowed, full load fails, and
// automatic load stepping must reach the closed-form equilibrium
//     F = 2 k (s - L0) w / s,   s = sqrt(L^2 + w^2).
TEST(StaticEquilibrium, LoadSteppingReachesTrussEquilibrium) {
    const double k = 100, span = 1, rest = 0.9, force = 200;
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="3" absoluteResidualStoppingThreshold="1e-11"
                       relativeInitialStoppingThreshold="0"/>
  <StaticSolver newtonSolver="@newton"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="-1 0 0  0 0 0  1 0 0"/>
  <FixedProjectiveConstraint indices="0 2"/>
  <SpringForceField spring="0 1 100 0 0.9  1 2 100 0 0.9"/>
  <ConstantForceField indices="1" forces="0 -200 0"/>
</Node>)");
    sim->step();
    double lo = 0, hi = 10; // bisection on the closed form
    for (int it = 0; it < 200; ++it) {
        const double w = 0.5 * (lo + hi), s = std::sqrt(span * span + w * w);
        (2 * k * (s - rest) * w / s < force ? lo : hi) = w;
    }
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    EXPECT_NEAR(x[1].y(), -lo, 1e-9 * lo);
    EXPECT_NEAR(x[1].x(), 0.0, 1e-12);
    EXPECT_GT(sim->statistics().loadIncrements, 1);
}

// Without load stepping the same solve fails, and says where.
TEST(StaticEquilibrium, NewtonFailureNamesTheDominantComponent) {
    try {
        test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="3" absoluteResidualStoppingThreshold="1e-11"
                       relativeInitialStoppingThreshold="0"/>
  <StaticSolver newtonSolver="@newton" loadStepping="off"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="-1 0 0  0 0 0  1 0 0"/>
  <FixedProjectiveConstraint indices="0 2"/>
  <SpringForceField name="string" spring="0 1 100 0 0.9  1 2 100 0 0.9"/>
  <ConstantForceField name="pull" indices="1" forces="0 -200 0"/>
</Node>)")
            ->step();
        FAIL() << "the solve should fail";
    } catch (const SceneError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("test.xml:4:"), std::string::npos) << m;
        EXPECT_NE(m.find("not converged in 3 iterations"), std::string::npos) << m;
        EXPECT_NE(m.find("/root/dofs point 1, y"), std::string::npos) << m;
        EXPECT_NE(m.find("/root/string"), std::string::npos) << m;
        EXPECT_NE(m.find("/root/pull"), std::string::npos) << m;
    }
}

} // namespace
} // namespace flexgraph
