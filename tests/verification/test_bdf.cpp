// BDFOdeSolver against references:
//  - its coefficients are the classical table (Hairer and Wanner, II.III.1);
//  - BDF-1 is EulerImplicitSolver bit for bit;
//  - on a linear oscillator the error at a fixed time falls as dt^p: p = 1
//    for BDF-1 and 2 for BDF-2 (and 2 for BDF-3..6, whose first steps are
//    BDF-1 and BDF-2 as in SOFA: their error is that of the start-up);
//  - undamped, the amplitude changes per step by |zeta|, the principal root
//    of the method's characteristic polynomial at h i omega, and zeta fitted
//    to the trajectory has the formula's one-step error O((omega h)^(k+1));
//  - start-up raises the order one step at a time; a state written between
//    steps restarts it; a step allocates nothing; rigid frames are refused.

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/solvers/BDFCoefficients.h"

#include "support/AllocationCounter.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

TEST(BDFCoefficients, EqualStepsGiveTheClassicalTable) {
    // Hairer and Wanner, Solving ODEs II, table III.1.1, as y_{n+1} = sum a_j y_{n+1-j} + h b f.
    const std::vector<std::vector<double>> a = {
        {1},
        {4.0 / 3, -1.0 / 3},
        {18.0 / 11, -9.0 / 11, 2.0 / 11},
        {48.0 / 25, -36.0 / 25, 16.0 / 25, -3.0 / 25},
        {300.0 / 137, -300.0 / 137, 200.0 / 137, -75.0 / 137, 12.0 / 137},
        {360.0 / 147, -450.0 / 147, 400.0 / 147, -225.0 / 147, 72.0 / 147, -10.0 / 147}};
    const double b[] = {1, 2.0 / 3, 6.0 / 11, 12.0 / 25, 60.0 / 137, 60.0 / 147};
    const double h = 0.01, next = 3.0;
    for (int k = 1; k <= 6; ++k) {
        double past[6];
        for (int j = 0; j < k; ++j)
            past[j] = next - (j + 1) * h;
        const BDFCoefficients c = BDFCoefficients::compute(next, past, k);
        EXPECT_NEAR(c.b, b[k - 1], 1e-12) << "order " << k;
        double sum = 0;
        for (int j = 1; j <= k; ++j) {
            EXPECT_NEAR(c.a[j], a[k - 1][j - 1], 1e-11) << "order " << k << " a" << j;
            sum += c.a[j];
        }
        EXPECT_NEAR(sum, 1.0, 1e-13);
    }
    const double one[] = {next - h};
    EXPECT_EQ(BDFCoefficients::compute(next, one, 1).b, 1.0); // exactly: BDF-1 is backward Euler
}

TEST(BDFCoefficients, UnequalStepsDifferentiateTheInterpolant) {
    // Variable-step BDF-2 (steps h then r h... here h_n = 0.02, h_{n-1} = 0.01):
    // exact on y = t^2, y' = 2t: the formula reproduces quadratics.
    const double next = 1.0, past[] = {0.98, 0.97};
    const BDFCoefficients c = BDFCoefficients::compute(next, past, 2);
    const double h = next - past[0];
    const double predicted = c.a[1] * past[0] * past[0] + c.a[2] * past[1] * past[1] + h * c.b * 2 * next;
    EXPECT_NEAR(predicted, next * next, 1e-14);
}

/// Mass m = 0.5 kg on a spring of k = 200 N/m (omega = 20 rad/s) along x,
/// stretched by 0.1 m at rest: x(t) = 0.1 cos(20 t).
std::string oscillator(const std::string& solver, double dt, const std::string& extra = "") {
    char step[64];
    std::snprintf(step, sizeof step, "%.17g", dt);
    return std::string(R"(<Node name="root" gravity="0 0 0" dt=")") + step + R"(">
  )" + solver +
           R"(
  <NewtonRaphsonSolver absoluteResidualStoppingThreshold="1e-13" relativeInitialStoppingThreshold="1e-14"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1.1 0 0"/>
  <UniformMass vertexMass="0.5"/>
  <FixedProjectiveConstraint indices="0"/>
  <SpringForceField spring="0 1 200 0 1"/>
  )" + extra +
           "\n</Node>";
}

std::string bdf(int order, const std::string& damping = "") {
    return "<BDFOdeSolver name=\"solver\" order=\"" + std::to_string(order) + "\" " + damping + "/>";
}

double displacement(Simulation& sim) {
    return test::componentAt<MechanicalObject3>(sim, "/dofs").d_position.value()[1].x() - 1.0;
}

TEST(BDFOdeSolver, OrderOneIsImplicitEulerBitForBit) {
    // A damped chain under gravity: nonlinear springs, Rayleigh damping, several Newton iterations.
    const auto chain = [](const std::string& solver) {
        return R"(<Node name="root" gravity="0 0 -9.81" dt="0.02">
  )" + solver + R"(
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  0.3 0 0  0.6 0 0.1  0.9 0 0"/>
  <UniformMass vertexMass="0.2"/>
  <FixedProjectiveConstraint indices="0"/>
  <SpringForceField spring="0 1 500 0.1 0.3  1 2 500 0.1 0.3  2 3 500 0.1 0.3"/>
</Node>)";
    };
    const std::string damping = R"(rayleighMass="0.3" rayleighStiffness="0.01")";
    auto euler = test::makeSimulation(chain("<EulerImplicitSolver " + damping + "/>"));
    auto bdf1 = test::makeSimulation(chain(bdf(1, damping)));
    const auto& a = test::componentAt<MechanicalObject3>(*euler, "/dofs");
    const auto& b = test::componentAt<MechanicalObject3>(*bdf1, "/dofs");
    for (int step = 0; step < 100; ++step) {
        euler->step();
        bdf1->step();
        for (int i = 0; i < 4; ++i) {
            ASSERT_EQ(a.d_position.value()[i], b.d_position.value()[i]) << "step " << step << " point " << i;
            ASSERT_EQ(a.d_velocity.value()[i], b.d_velocity.value()[i]) << "step " << step << " point " << i;
        }
    }
    EXPECT_EQ(euler->statistics().newtonIterations, bdf1->statistics().newtonIterations);
    EXPECT_GT(bdf1->statistics().newtonIterations, 100); // nonlinear: more than one iteration per step
}

/// |x(T) - 0.1 cos(20 T)| at T = 0.5 s with n steps.
double errorAtHalfSecond(int order, int n) {
    auto sim = test::makeSimulation(oscillator(bdf(order), 0.5 / n));
    for (int i = 0; i < n; ++i)
        sim->step();
    return std::abs(displacement(*sim) - 0.1 * std::cos(20 * 0.5));
}

TEST(BDFOdeSolver, ConvergenceOrderOnALinearOscillator) {
    // Measured order log2(e(2 dt) / e(dt)) at dt = 0.5 s / 1600 (omega dt = 0.00625).
    const double expected[] = {1, 2, 2, 2, 2, 2}; // 3..6: limited by the BDF-1 first step's O(dt^2) error
    for (int k = 1; k <= 6; ++k) {
        const double e400 = errorAtHalfSecond(k, 400), e800 = errorAtHalfSecond(k, 800);
        const double e1600 = errorAtHalfSecond(k, 1600);
        const double p = std::log2(e800 / e1600);
        std::printf("BDF-%d: error %.3e, %.3e, %.3e (400, 800, 1600 steps): measured order %.3f then %.3f\n", k, e400,
                    e800, e1600, std::log2(e400 / e800), p);
        EXPECT_NEAR(p, expected[k - 1], 0.05) << "BDF-" << k;
    }
}

/// The principal root of (1 - z b) zeta^k = sum_j a_j zeta^{k-j}, z = h i omega:
/// the root nearest exp(z).
std::complex<double> principalRoot(int k, double omegaH) {
    double past[6];
    for (int j = 0; j < k; ++j)
        past[j] = -(j + 1.0);
    const BDFCoefficients c = BDFCoefficients::compute(0.0, past, k);
    const std::complex<double> z(0, omegaH), lead = 1.0 - z * c.b;
    Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(k, k);
    for (int j = 1; j <= k; ++j)
        companion(0, j - 1) = c.a[j] / lead;
    for (int i = 1; i < k; ++i)
        companion(i, i - 1) = 1;
    const Eigen::VectorXcd roots = Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(companion).eigenvalues();
    std::complex<double> best = roots[0];
    for (int i = 1; i < k; ++i)
        if (std::abs(roots[i] - std::exp(z)) < std::abs(best - std::exp(z)))
            best = roots[i];
    return best;
}

TEST(BDFOdeSolver, UndampedOscillatorEnergyFollowsTheAmplificationFactor) {
    // omega dt = 0.25; the energy ratio over N steps after 100 against |zeta|^(2 N):
    // N = 1000, or 200 for BDF-1, whose energy would otherwise fall to round-off.
    const double dt = 0.25 / 20;
    for (int k = 1; k <= 6; ++k) {
        auto sim = test::makeSimulation(oscillator(bdf(k), dt));
        for (int i = 0; i < 100; ++i) // start-up and the parasitic roots die out
            sim->step();
        const double e0 = sim->totalEnergy();
        const int n = k == 1 ? 200 : 1000;
        for (int i = 0; i < n; ++i)
            sim->step();
        const double measured = std::pow(sim->totalEnergy() / e0, 0.5 / n);
        const double predicted = std::abs(principalRoot(k, 0.25));
        std::printf("BDF-%d: |zeta| predicted %.9f, measured %.9f\n", k, predicted, measured);
        EXPECT_NEAR(measured, predicted, 0.01 * std::abs(1 - predicted) + 1e-9) << "BDF-" << k;
    }
}

/// The per-step factor zeta = r e^(i theta) of the oscillation the solver
/// produces at omega h: after the start-up and the parasitic roots have died
/// out (400 steps) the displacements obey x_{n+1} = p x_n - q x_{n-1} with
/// p = 2 r cos(theta), q = r^2; p and q are fitted by least squares over 200 steps.
std::complex<double> measuredRoot(int order, double omegaH) {
    auto sim = test::makeSimulation(oscillator(bdf(order), omegaH / 20));
    for (int i = 0; i < 400; ++i)
        sim->step();
    std::vector<double> x;
    for (int i = 0; i < 200; ++i) {
        sim->step();
        x.push_back(displacement(*sim));
    }
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    for (std::size_t n = 1; n + 1 < x.size(); ++n) {
        const Eigen::Vector2d row(x[n], -x[n - 1]);
        normal += row * row.transpose();
        rhs += row * x[n + 1];
    }
    const Eigen::Vector2d pq = normal.ldlt().solve(rhs);
    const double r = std::sqrt(pq[1]);
    return std::polar(r, std::acos(pq[0] / (2 * r)));
}

TEST(BDFOdeSolver, MeasuredRootShowsTheFormulasOrder) {
    // The one-step error |log(zeta) - i omega h| of BDF-k is O((omega h)^(k+1)):
    // measured at omega h = 0.2 and 0.1, its ratio gives k, which the error at
    // T cannot show (the start-up's O(h^2) dominates it), and it matches the
    // predicted root.
    for (int k = 1; k <= 6; ++k) {
        double error[2];
        for (int i = 0; i < 2; ++i) {
            const double y = i == 0 ? 0.2 : 0.1;
            const std::complex<double> measured = measuredRoot(k, y), predicted = principalRoot(k, y);
            error[i] = std::abs(std::log(measured) - std::complex<double>(0, y));
            const double expected = std::abs(std::log(predicted) - std::complex<double>(0, y));
            std::printf("BDF-%d, omega h = %.1f: one-step error %.4e (predicted %.4e)\n", k, y, error[i], expected);
            EXPECT_NEAR(error[i], expected, 1e-3 * expected) << "BDF-" << k << " at omega h = " << y;
        }
        const double p = std::log2(error[0] / error[1]) - 1;
        std::printf("BDF-%d: measured order of the formula %.3f\n", k, p);
        EXPECT_NEAR(p, k, 0.1) << "BDF-" << k;
    }
}

TEST(BDFOdeSolver, StartUpRaisesTheOrderOneStepAtATime) {
    auto sim = test::makeSimulation(oscillator(bdf(4), 0.01));
    const BaseData* current = test::findByPath(sim->root(), "/solver")->findField("currentOrder");
    ASSERT_NE(current, nullptr);
    for (const char* expected : {"1", "2", "3", "4", "4"}) {
        sim->step();
        EXPECT_EQ(current->text(), expected);
    }
    // A state written between steps (here, the point moved) restarts the history.
    auto& dofs = test::componentAt<MechanicalObject3>(*sim, "/dofs");
    dofs.d_position.edit()[1].x() += 0.01;
    sim->step();
    EXPECT_EQ(current->text(), "1");
    sim->step();
    EXPECT_EQ(current->text(), "2");
}

TEST(BDFOdeSolver, AStepAllocatesNothing) {
    for (int k : {2, 6}) {
        auto sim = test::makeSimulation(
            oscillator(bdf(k, R"(rayleighMass="0.1" rayleighStiffness="0.01")"), 0.01)); // start-up in warm-up
        EXPECT_EQ(test::allocationsDuringSteps(*sim, 20, 3), 0) << "BDF-" << k;
    }
}

TEST(BDFOdeSolver, RigidFramesAreRefused) {
    try {
        test::makeSimulation(R"(<Node name="root">
  <BDFOdeSolver name="solver" order="2"/> <SparseLDLSolver/>
  <MechanicalObject name="frame" template="Rigid3d" position="0 0 0 0 0 0 1"/>
  <UniformMass vertexMass="1 1 [1 0 0,0 1 0,0 0 1]"/>
</Node>)");
        FAIL() << "a rigid state was accepted";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("/root/solver"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("Rigid3d"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace flexgraph
