// Projected block Jacobi (components/lagrangian/ProjectedJacobi.h, SOFA's
// ImprovedJacobiConstraintSolver) against small problems with analytic
// solutions, side by side with projected Gauss-Seidel (ProjectedGaussSeidel.h):
//   signorini   two coupled contacts, one active and one open, then both
//               active: lambda = W_AA^-1 (-delta_A) on the active set;
//   mixed       a 3-row bilateral block and a contact, solution chosen first;
//   friction    one contact sticking (|t| < mu n) and one sliding: lambda_t
//               = -mu lambda_n t / |t|;
//   spectral    three rows coupled by 0.9: plain Jacobi's iteration matrix
//               has the eigenvalue 1 - 2.8 and diverges; SOFA's spectral
//               correction rho = min(1, 1.8 / 2.8) makes it converge;
//   momentum    useConjugateResidue reaches the same solution.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "components/lagrangian/ProjectedGaussSeidel.h"
#include "components/lagrangian/ProjectedJacobi.h"
#include "framework/core/Component.h"

namespace flexgraph {
namespace {

struct Owner final : Component {};

struct Problem {
    ConstraintProblem p;
    Owner owner;

    /// One block per law in `laws` (sizes 1, 3 or the contact's 3), W and delta given.
    Problem(const std::vector<std::pair<ConstraintLaw, int>>& blocks, const Eigen::MatrixXd& w,
            const Eigen::VectorXd& delta, double mu = 0) {
        for (const auto& [law, size] : blocks)
            p.addBlock(law, size, mu, owner);
        for (int i = 0; i < delta.size(); ++i)
            p.setViolation(i, delta[i]);
        p.compliance() = w;
        p.lambda().setZero(delta.size());
    }
};

struct Solved {
    Eigen::VectorXd lambda;
    ConstraintSolveReport report;
};

Solved jacobi(Problem& problem, JacobiSettings s = {}) {
    ProjectedJacobi solver;
    Solved out;
    out.report = solver.solve(problem.p, s);
    out.lambda = problem.p.lambda();
    return out;
}

Solved gaussSeidel(Problem& problem, double tolerance) {
    ProjectedGaussSeidel solver;
    GaussSeidelSettings s;
    s.maxIterations = 100000;
    s.tolerance = tolerance;
    problem.p.lambda().setZero(problem.p.rowCount());
    Solved out;
    out.report = solver.solve(problem.p, s);
    out.lambda = problem.p.lambda();
    return out;
}

JacobiSettings tight(int maxIterations = 100000) {
    JacobiSettings s;
    s.maxIterations = maxIterations;
    s.tolerance = 1e-14;
    s.scaleTolerance = false;
    return s;
}

void expectBoth(const std::string& name, Problem& problem, const Eigen::VectorXd& exact, JacobiSettings s = tight()) {
    const Solved j = jacobi(problem, s);
    const Solved g = gaussSeidel(problem, 1e-14);
    std::printf("%s: Jacobi %d iterations (error %.1e, lambda off by %.1e), Gauss-Seidel %d sweeps (off by %.1e)\n",
                name.c_str(), j.report.iterations, j.report.error, (j.lambda - exact).cwiseAbs().maxCoeff(),
                g.report.iterations, (g.lambda - exact).cwiseAbs().maxCoeff());
    EXPECT_TRUE(j.report.converged) << name;
    EXPECT_TRUE(g.report.converged) << name;
    EXPECT_LT((j.lambda - exact).cwiseAbs().maxCoeff(), 1e-12) << name;
    EXPECT_LT((g.lambda - exact).cwiseAbs().maxCoeff(), 1e-12) << name;
}

const std::vector<std::pair<ConstraintLaw, int>> twoContacts = {{ConstraintLaw::Unilateral, 1},
                                                                {ConstraintLaw::Unilateral, 1}};

TEST(ProjectedJacobi, SolvesSignorinisLawOnTheActiveSet) {
    Eigen::Matrix2d w;
    w << 2, 1, 1, 2;
    // Row 0 penetrates, row 1 is open: lambda = (0.5, 0), gap 1 + 0.5 on row 1.
    Problem open(twoContacts, w, Eigen::Vector2d(-1, 1));
    expectBoth("one active", open, Eigen::Vector2d(0.5, 0));
    // Both penetrate: lambda = W^-1 (1, 1) = (1/3, 1/3).
    Problem both(twoContacts, w, Eigen::Vector2d(-1, -1));
    expectBoth("both active", both, Eigen::Vector2d(1.0 / 3, 1.0 / 3));
}

TEST(ProjectedJacobi, SolvesABilateralBlockWithAContact) {
    Eigen::Matrix4d w;
    w << 4, 1, 0, 1, 1, 5, 1, 0, 0, 1, 4, 1, 1, 0, 1, 3;
    const Eigen::Vector4d exact(0.2, -0.1, 0.3, 0.4); // the contact pushes, its gap closes
    Problem mixed({{ConstraintLaw::Bilateral, 3}, {ConstraintLaw::Unilateral, 1}}, w, -(w * exact));
    expectBoth("bilateral and contact", mixed, exact);
}

TEST(ProjectedJacobi, SolvesCoulombsLawSticking) {
    const double mu = 0.5, c = 1e-3; // an isotropic contact of compliance c (m/N)
    // Penetration 1 mm, slip 0.2 mm: the stick force 0.2 N is within mu * 1 N.
    Problem stick({{ConstraintLaw::FrictionContact, 3}}, c * Eigen::Matrix3d::Identity(),
                  Eigen::Vector3d(-1e-3, 2e-4, 0), mu);
    expectBoth("sticking", stick, Eigen::Vector3d(1, -0.2, 0));
    // Slip (0.6, 0.8) mm needs 1 N, above mu * 1 N: it slides, friction mu lambda_n against the slip.
    Problem slide({{ConstraintLaw::FrictionContact, 3}}, c * Eigen::Matrix3d::Identity(),
                  Eigen::Vector3d(-1e-3, 6e-4, 8e-4), mu);
    expectBoth("sliding", slide, Eigen::Vector3d(1, -0.3, -0.4));
}

TEST(ProjectedJacobi, SpectralCorrectionMakesStronglyCoupledRowsConverge) {
    Eigen::Matrix3d w;
    w << 1, 0.9, 0.9, 0.9, 1, 0.9, 0.9, 0.9, 1; // eigenvalues 2.8, 0.1, 0.1
    const Eigen::Vector3d exact(1, 2, 3);
    const std::vector<std::pair<ConstraintLaw, int>> rows = {
        {ConstraintLaw::Bilateral, 1}, {ConstraintLaw::Bilateral, 1}, {ConstraintLaw::Bilateral, 1}};
    Problem plain(rows, w, -(w * exact));
    const Solved diverged = jacobi(plain, tight(200));
    std::printf("plain Jacobi after 200 iterations: error %.2e, |lambda| %.2e\n", diverged.report.error,
                diverged.lambda.norm());
    EXPECT_FALSE(diverged.report.converged);
    EXPECT_GT(diverged.lambda.norm(), 1e6); // (1 - 2.8)^200 growth
    JacobiSettings spectral = tight();
    spectral.spectralCorrection = true;
    EXPECT_NEAR(ProjectedJacobi::stepFactor(w, spectral), 1.8 / 2.8, 1e-12);
    Problem corrected(rows, w, -(w * exact));
    expectBoth("spectral correction", corrected, exact, spectral);
    // The cap: on compliances far below 1 m/N, rho is the factor itself.
    spectral.spectralFactor = 0.4;
    EXPECT_DOUBLE_EQ(ProjectedJacobi::stepFactor(1e-4 * w, spectral), 0.4);
}

TEST(ProjectedJacobi, ConjugateResidueReachesTheSameSolution) {
    Eigen::Matrix2d w;
    w << 2, 1, 1, 2;
    JacobiSettings momentum = tight(2000);
    momentum.conjugateResidue = true;
    momentum.conjugateResidueSpeed = 1; // beta = k / maxIterations
    Problem both(twoContacts, w, Eigen::Vector2d(-1, -1));
    expectBoth("conjugate residue", both, Eigen::Vector2d(1.0 / 3, 1.0 / 3), momentum);
}

TEST(ProjectedJacobi, StartsFromZeroAndIsDeterministic) {
    Eigen::Matrix2d w;
    w << 2, 1, 1, 2;
    Problem a(twoContacts, w, Eigen::Vector2d(-1, -1)), b(twoContacts, w, Eigen::Vector2d(-1, -1));
    b.p.lambda() = Eigen::Vector2d(7, 7); // a start guess is ignored, as in SOFA
    const Solved x = jacobi(a, tight()), y = jacobi(b, tight());
    EXPECT_EQ(x.report.iterations, y.report.iterations);
    EXPECT_EQ(x.lambda[0], y.lambda[0]);
    EXPECT_EQ(x.lambda[1], y.lambda[1]);
}

} // namespace
} // namespace flexgraph
