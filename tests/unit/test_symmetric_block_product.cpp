// SymmetricBlockProduct: y = A x by 3 x 3 blocks equals the dense product of
// the symmetric matrix, for patterns whose blocks are full, partial or only
// diagonal, after a pattern change, and (by the scalar product) for a size
// that is not a multiple of 3; a matrix large enough to be cut into parts
// gives the same bits on one thread and on two.

#include <random>

#include <gtest/gtest.h>

#include "framework/core/WorkerPool.h"
#include "framework/linalg/SymmetricBlockProduct.h"

namespace flexgraph {
namespace {

/// A random symmetric matrix of `n` DOFs with `couplings` random entries
/// (scalar, so blocks are partly filled) and a dominant diagonal.
void assembleRandom(SparseAssembler& a, int n, int couplings, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> dof(0, n - 1);
    std::uniform_real_distribution<double> value(-1, 1);
    a.configure(n, std::vector<std::uint8_t>(static_cast<std::size_t>(n), 0));
    a.begin();
    for (int d = 0; d < n; ++d)
        a.add(d, d, 10 + value(rng));
    for (int k = 0; k < couplings; ++k) {
        const int r = dof(rng), c = dof(rng);
        const double v = value(rng);
        a.add(r, c, v);
        a.add(c, r, v);
    }
    a.finish();
}

double productError(const SparseAssembler& a) {
    const Eigen::MatrixXd dense = Eigen::MatrixXd(a.matrix()).selfadjointView<Eigen::Lower>();
    SymmetricBlockProduct product;
    product.update(a.matrix(), a.patternVersion());
    const DofVector x = DofVector::LinSpaced(a.size(), -1, 2);
    DofVector y;
    product.multiply(x, y);
    return (y - dense * x).lpNorm<Eigen::Infinity>() / (dense * x).lpNorm<Eigen::Infinity>();
}

TEST(SymmetricBlockProduct, EqualsTheDenseProduct) {
    SparseAssembler a;
    for (const int couplings : {0, 5, 40, 400}) {
        assembleRandom(a, 30, couplings, static_cast<unsigned>(couplings));
        EXPECT_LT(productError(a), 1e-15) << couplings << " couplings";
    }
}

TEST(SymmetricBlockProduct, ASizeNotAMultipleOfThreeTakesTheScalarProduct) {
    SparseAssembler a;
    assembleRandom(a, 31, 60, 7);
    EXPECT_LT(productError(a), 1e-15);
}

TEST(SymmetricBlockProduct, FollowsAPatternChange) {
    SparseAssembler a, b;
    assembleRandom(a, 12, 10, 1);
    assembleRandom(b, 12, 30, 2); // another pattern, another version
    SymmetricBlockProduct product;
    const DofVector x = DofVector::LinSpaced(12, 1, 3);
    DofVector y;
    product.update(a.matrix(), a.patternVersion());
    product.update(b.matrix(), b.patternVersion());
    product.multiply(x, y);
    const Eigen::MatrixXd dense = Eigen::MatrixXd(b.matrix()).selfadjointView<Eigen::Lower>();
    EXPECT_LT((y - dense * x).lpNorm<Eigen::Infinity>(), 1e-14);
}

TEST(SymmetricBlockProduct, APartitionedProductIsTheSameOnAnyThreadCount) {
    SparseAssembler a;
    assembleRandom(a, 3 * 6000, 40000, 11); // about 45 000 blocks: several parts
    SymmetricBlockProduct product;
    product.update(a.matrix(), a.patternVersion());
    const DofVector x = DofVector::LinSpaced(a.size(), -1, 1);
    DofVector scalar, one, two;
    multiplySymmetricLower(a.matrix(), x, scalar);
    product.multiply(x, one);
    WorkerPool::shared().setThreadCount(2);
    product.multiply(x, two);
    WorkerPool::shared().setThreadCount(1);
    EXPECT_EQ(one, two);
    EXPECT_LT((one - scalar).lpNorm<Eigen::Infinity>(), 1e-14 * scalar.lpNorm<Eigen::Infinity>());
}

} // namespace
} // namespace flexgraph
