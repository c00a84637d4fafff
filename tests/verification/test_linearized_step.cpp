// The Newton start of a backward Euler step, and SOFA's linearised step:
//  - at q0 with Rayleigh damping, the one-pass start (value, gradient and
//    Hessian, K(q0) shared with the damping matrix) gives the bits of the
//    separate evaluations;
//  - one Newton iteration from q0 (newtonGuess="current") is SOFA's
//    EulerImplicitSolver step, (M + h (alpha M + beta K) + h^2 K) dv =
//    h (f0 - (h + beta) K v0 - alpha M v0), solved here densely from the
//    assembled M, K and f (K = -df/dx);
//  - computeResidual publishes the step's final residual: the incremental
//    potential's gradient at the new state, reduced to the free DOFs.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/solvers/Objectives.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double alpha = 0.1, beta = 0.05, dt = 0.01;

/// A 3 x 3 x 4-node bar of corotated tetrahedra, clamped at z = 0, sagging
/// under gravity from a velocity field; `newton` sets the Newton solve.
std::string bar(const std::string& newton, const std::string& solverFields = "") {
    return R"(<Node name="root" gravity="0 -9.81 0" dt=")" + std::to_string(dt) + R"(">
  <EulerImplicitSolver name="solver" rayleighMass=")" +
           std::to_string(alpha) + R"(" rayleighStiffness=")" + std::to_string(beta) + R"(" newtonGuess="current" )" +
           solverFields + R"(/>
  )" + newton +
           R"(
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" min="0 0 0" max="0.1 0.1 0.3" n="3 3 4"/>
  <MechanicalObject name="state" template="Vec3d"/>
  <TetrahedronSetTopologyContainer name="tetras"/>
  <Hexa2TetraTopologicalMapping input="@grid" output="@tetras"/>
  <DiagonalMass massDensity="1000" topology="@tetras"/>
  <TetrahedronFEMForceField method="large" youngModulus="2e5" poissonRatio="0.4" topology="@tetras"/>
  <BoxROI name="clamp" box="-0.01 -0.01 -0.01 0.11 0.11 0.001"/>
  <FixedProjectiveConstraint indices="@clamp.indices"/>
</Node>)";
}

/// A velocity that bends the bar: v = (0, 0.2 z, 0.05 x).
DofVector bendingVelocity(const Configuration& q) {
    DofVector v(static_cast<Eigen::Index>(q.q.size()));
    for (std::size_t i = 0; i < q.q.size(); i += 3) {
        v[static_cast<Eigen::Index>(i)] = 0;
        v[static_cast<Eigen::Index>(i + 1)] = 0.2 * q.q[i + 2];
        v[static_cast<Eigen::Index>(i + 2)] = 0.05 * q.q[i];
    }
    return v;
}

Eigen::MatrixXd full(const SparseAssembler& a) {
    return Eigen::MatrixXd(a.matrix()).selfadjointView<Eigen::Lower>();
}

TEST(LinearizedStep, OnePassStartAtQ0GivesTheBitsOfSeparateEvaluations) {
    auto sim = test::makeSimulation(bar(""));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q0;
    DofVector v0;
    system.gather(q0, v0);
    v0 = bendingVelocity(q0);
    system.zeroFixed(v0);

    IncrementalPotential onePass(system), separate(system);
    onePass.beginStep(q0, v0, dt, {alpha, beta});
    separate.beginStep(q0, v0, dt, {alpha, beta});
    SparseAssembler hOnePass, hSeparate;
    hOnePass.configure(system.dofMap());
    hSeparate.configure(system.dofMap());
    DofVector gOnePass, gSeparate;

    hOnePass.begin();
    const double valueOnePass = onePass.valueGradientAndHessian(q0, gOnePass, hOnePass);
    hOnePass.finish();
    const double valueSeparate = separate.value(q0); // assembles C' = beta K(q0) on its own
    hSeparate.begin();
    separate.gradientAndHessian(q0, gSeparate, hSeparate);
    hSeparate.finish();
    EXPECT_EQ(valueOnePass, valueSeparate);
    EXPECT_EQ(gOnePass, gSeparate);
    EXPECT_EQ(full(hOnePass), full(hSeparate));
    EXPECT_GT(full(hOnePass).norm(), 0);

    // Away from q0 the damping term C' d is not zero: equal bits say the two
    // damping matrices are the same.
    Configuration q;
    system.retract(q0, v0, dt, q);
    DofVector g1, g2;
    EXPECT_EQ(onePass.valueAndGradient(q, g1), separate.valueAndGradient(q, g2));
    EXPECT_EQ(g1, g2);
}

TEST(LinearizedStep, OneIterationFromQ0IsSofasEulerImplicitStep) {
    auto sim =
        test::makeSimulation(bar(R"(<NewtonRaphsonSolver maxNbIterationsNewton="1" acceptAtIterationLimit="true"/>)"));
    MechanicalSystem& system = test::firstSystem(*sim);
    auto& state = test::componentAt<MechanicalObject3>(*sim, "/state");
    Configuration q0;
    DofVector v0;
    system.gather(q0, v0);
    v0 = bendingVelocity(q0);
    system.zeroFixed(v0);
    {
        auto& velocity = state.d_velocity.edit();
        for (std::size_t i = 0; i < velocity.size(); ++i)
            velocity[i] = v0.segment<3>(static_cast<Eigen::Index>(3 * i));
    }

    // SOFA's step, with K = -df/dx (flexgraph's sign), on the free DOFs.
    const int n = system.dofCount();
    DenseAccumulator mass(n), stiffness(n);
    system.addMassMatrix(q0, mass, 1.0);
    system.addStiffness(q0, stiffness, 1.0);
    DofVector f0 = DofVector::Zero(n);
    system.addForce(q0, f0);
    const Eigen::MatrixXd& M = mass.matrix;
    const Eigen::MatrixXd& K = stiffness.matrix;
    const Eigen::MatrixXd A = M + dt * (alpha * M + beta * K) + dt * dt * K;
    const DofVector b = dt * (f0 - (dt + beta) * K * v0 - alpha * M * v0);
    std::vector<int> free;
    for (int d = 0; d < n; ++d)
        if (!system.fixedDofs()[static_cast<std::size_t>(d)])
            free.push_back(d);
    ASSERT_LT(free.size(), static_cast<std::size_t>(n)); // the clamp holds some DOFs
    const auto m = static_cast<Eigen::Index>(free.size());
    Eigen::MatrixXd Af(m, m);
    DofVector bf(m);
    for (Eigen::Index i = 0; i < m; ++i) {
        bf[i] = b[free[static_cast<std::size_t>(i)]];
        for (Eigen::Index j = 0; j < m; ++j)
            Af(i, j) = A(free[static_cast<std::size_t>(i)], free[static_cast<std::size_t>(j)]);
    }
    const DofVector dvFree = Af.ldlt().solve(bf);
    DofVector v1 = v0;
    for (Eigen::Index i = 0; i < m; ++i)
        v1[free[static_cast<std::size_t>(i)]] += dvFree[i];

    sim->step();
    Configuration q1;
    DofVector v1Simulated;
    system.gather(q1, v1Simulated);
    double worst = 0, largest = 0;
    for (int d : free) {
        const double expected = q0.q[static_cast<std::size_t>(d)] + dt * v1[d];
        worst = std::max(worst, std::abs(q1.q[static_cast<std::size_t>(d)] - expected));
        largest = std::max(largest, std::abs(dt * v1[d]));
    }
    // The same linear system, solved by another factorisation: round-off
    // of the step's size.
    EXPECT_LT(worst, 1e-10 * largest) << "largest displacement " << largest;
    EXPECT_LT((v1Simulated - v1).lpNorm<Eigen::Infinity>(), 1e-8 * v1.lpNorm<Eigen::Infinity>());
}

/// |P^T g| at q1 for the step from (q0, v0): the residual Newton ends with.
double stepResidual(MechanicalSystem& system, const Configuration& q0, const DofVector& v0, const Configuration& q1) {
    IncrementalPotential phi(system);
    phi.beginStep(q0, v0, dt, {alpha, beta});
    DofVector g;
    phi.gradient(q1, g);
    system.reduce(q1, g);
    double sum = 0;
    for (int d = 0; d < g.size(); ++d)
        if (!system.fixedDofs()[static_cast<std::size_t>(d)])
            sum += g[d] * g[d];
    return std::sqrt(sum);
}

TEST(LinearizedStep, ComputeResidualPublishesTheStepsFinalResidual) {
    double residuals[2] = {0, 0}; // one iteration, converged
    for (const bool oneIteration : {true, false}) {
        auto sim = test::makeSimulation(
            bar(oneIteration ? R"(<NewtonRaphsonSolver maxNbIterationsNewton="1" acceptAtIterationLimit="true"/>)" : "",
                R"(computeResidual="true")"));
        MechanicalSystem& system = test::firstSystem(*sim);
        const BaseData* residual = test::componentAt<Component>(*sim, "/solver").findField("residual");
        ASSERT_NE(residual, nullptr);
        Configuration q0, q1;
        DofVector v0, v1;
        sim->step(); // a step with a velocity to start from
        system.gather(q0, v0);
        sim->step();
        system.gather(q1, v1);
        const double expected = stepResidual(system, q0, v0, q1);
        const double published = std::stod(residual->text());
        EXPECT_NEAR(published, expected, 1e-6 * expected) << (oneIteration ? "one iteration" : "converged");
        residuals[oneIteration ? 0 : 1] = published;
    }
    EXPECT_GT(residuals[0], 1e-6); // N: what one linearisation leaves
    EXPECT_LT(residuals[1], 1e-3 * residuals[0]);
}

} // namespace
} // namespace flexgraph
