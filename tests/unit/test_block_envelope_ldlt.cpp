// BlockEnvelopeLDLT (SparseLDLSolver's envelope factorisation in dense node
// blocks) against a dense solve and against the scalar EnvelopeLDLT: on a
// ring of 6-DOF nodes numbered at random, with two "hands" coupled to a few
// ring nodes; on 3-DOF nodes; on an indefinite matrix (the same pivots as the
// scalar factorisation); on a singular one.

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "framework/solvers/BlockEnvelopeLDLT.h"
#include "framework/solvers/EnvelopeLDLT.h"

namespace flexgraph {
namespace {

/// The lower triangle of a symmetric matrix of `nodes` blocks of `b` coupled
/// in a ring numbered at random, plus two extra nodes each coupled to three
/// ring nodes; `shift` on the diagonal (dominant when large).
SparseMatrix ringWithHands(int nodes, int b, double shift, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    const int n = b * (nodes + 2);
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
    std::vector<int> node(static_cast<std::size_t>(nodes + 2));
    for (int a = 0; a < nodes + 2; ++a)
        node[a] = a;
    std::shuffle(node.begin(), node.end(), rng);
    const auto couple = [&](int p, int q) {
        for (int r = 0; r < b; ++r)
            for (int c = 0; c < b; ++c) {
                const double v = u(rng);
                dense(b * p + r, b * q + c) += v;
                dense(b * q + c, b * p + r) += v;
            }
    };
    for (int k = 0; k < nodes; ++k)
        couple(node[k], node[(k + 1) % nodes]);
    for (int k = 0; k < 3; ++k) {
        couple(node[nodes], node[k]);
        couple(node[nodes + 1], node[nodes / 2 + k]);
    }
    for (int i = 0; i < n; ++i)
        dense(i, i) += shift;
    const SparseMatrix full = dense.sparseView();
    return full.triangularView<Eigen::Lower>();
}

Eigen::MatrixXd fullOf(const SparseMatrix& lower) {
    return Eigen::MatrixXd(lower).selfadjointView<Eigen::Lower>();
}

template <int B>
void expectSolvesLikeDense(double shift, bool positive) {
    const SparseMatrix a = ringWithHands(40, B, shift, 7);
    ASSERT_TRUE(BlockEnvelopeLDLT<B>::fits(a));
    BlockEnvelopeLDLT<B> ldl;
    ldl.analyzePattern(a);
    // Reverse Cuthill-McKee on the node graph: a band of a few blocks.
    EXPECT_LE(ldl.envelopeBlocks(), static_cast<std::size_t>(5 * 42));
    ASSERT_TRUE(ldl.factorize(a));
    EXPECT_EQ(ldl.allPivotsPositive(), positive);
    EnvelopeLDLT scalar;
    scalar.analyzePattern(a);
    ASSERT_TRUE(scalar.factorize(a));
    EXPECT_EQ(scalar.allPivotsPositive(), positive);
    const DofVector b = DofVector::LinSpaced(a.rows(), -1, 2);
    DofVector x, y;
    ldl.solve(b, x);
    scalar.solve(b, y);
    const Eigen::MatrixXd full = fullOf(a);
    const DofVector reference = full.fullPivLu().solve(b);
    EXPECT_LT((x - reference).norm(), 1e-10 * reference.norm());
    EXPECT_LT((x - y).norm(), 1e-10 * reference.norm());
    // Refactorising other values with the same pattern gives their solution.
    const SparseMatrix scaled = -2.0 * a;
    ASSERT_TRUE(ldl.factorize(scaled));
    ldl.solve(b, y);
    EXPECT_LT((-2.0 * y - x).norm(), 1e-12 * x.norm());
}

TEST(BlockEnvelopeLDLT, SolvesARingOfRigidNodesAsADenseFactorisationDoes) {
    expectSolvesLikeDense<6>(20.0, true);
}

TEST(BlockEnvelopeLDLT, SolvesARingOfPointNodesAsADenseFactorisationDoes) {
    expectSolvesLikeDense<3>(12.0, true);
}

TEST(BlockEnvelopeLDLT, SolvesAnIndefiniteMatrixAndReportsNegativePivots) {
    expectSolvesLikeDense<6>(-0.5, false);
}

TEST(BlockEnvelopeLDLT, FailsOnAZeroPivot) {
    Eigen::MatrixXd dense = Eigen::MatrixXd::Identity(6, 6);
    dense(4, 4) = dense(5, 5) = dense(4, 5) = dense(5, 4) = 1; // the last pivot is 1 - 1 = 0
    const SparseMatrix full = dense.sparseView();
    const SparseMatrix a = full.triangularView<Eigen::Lower>();
    BlockEnvelopeLDLT<6> ldl;
    ldl.analyzePattern(a);
    EXPECT_FALSE(ldl.factorize(a));
    BlockEnvelopeLDLT<3> ldl3;
    ldl3.analyzePattern(a);
    EXPECT_FALSE(ldl3.factorize(a));
}

} // namespace
} // namespace flexgraph
