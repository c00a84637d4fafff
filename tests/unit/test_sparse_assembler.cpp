// SparseAssembler: the lower triangle it assembles equals a dense assembly;
// replays keep the pattern; a changed sequence rebuilds it; fixed DOFs are
// eliminated.

#include <gtest/gtest.h>

#include "framework/linalg/SparseAssembler.h"

namespace flexgraph {
namespace {

void addPattern(MatrixAccumulator& m, double scale, bool extra) {
    Mat3 b;
    b << 4, 1, 0, 1, 5, 2, 0, 2, 6;
    m.addPairBlock(0, 3, scale * b);
    m.addPairBlock(3, 6, 0.5 * scale * b);
    if (extra)
        m.addPairBlock(0, 6, b);
}

Eigen::MatrixXd full(const SparseAssembler& a) {
    return Eigen::MatrixXd(a.matrix()).selfadjointView<Eigen::Lower>();
}

TEST(SparseAssembler, MatchesDenseAssembly) {
    SparseAssembler a;
    a.configure(9, std::vector<std::uint8_t>(9, 0));
    a.begin();
    addPattern(a, 1.0, false);
    a.finish();
    DenseAccumulator d(9);
    addPattern(d, 1.0, false);
    EXPECT_EQ(full(a), d.matrix);
    DofVector x = DofVector::LinSpaced(9, 1, 9), y;
    a.multiply(x, y);
    EXPECT_LT((y - d.matrix * x).norm(), 1e-12);
}

TEST(SparseAssembler, ReplayKeepsThePatternAndChangeRebuildsIt) {
    SparseAssembler a;
    a.configure(9, std::vector<std::uint8_t>(9, 0));
    a.begin();
    addPattern(a, 1.0, false);
    a.finish();
    const auto version = a.patternVersion();
    a.begin();
    addPattern(a, 2.0, false);
    a.finish();
    EXPECT_EQ(a.patternVersion(), version);
    DenseAccumulator d(9);
    addPattern(d, 2.0, false);
    EXPECT_EQ(full(a), d.matrix);

    a.begin();
    addPattern(a, 2.0, true); // a new coupling appears, as a contact would
    a.finish();
    EXPECT_NE(a.patternVersion(), version);
    DenseAccumulator e(9);
    addPattern(e, 2.0, true);
    EXPECT_EQ(full(a), e.matrix);
}

TEST(SparseAssembler, FixedDofsHaveUnitDiagonalAndNoCoupling) {
    std::vector<std::uint8_t> fixed(9, 0);
    fixed[3] = fixed[4] = fixed[5] = 1;
    SparseAssembler a;
    a.configure(9, fixed);
    a.begin();
    addPattern(a, 1.0, false);
    a.finish();
    const Eigen::MatrixXd m = full(a);
    for (int d = 3; d < 6; ++d) {
        EXPECT_EQ(m(d, d), 1.0);
        EXPECT_EQ(m.row(d).cwiseAbs().sum(), 1.0);
    }
    EXPECT_EQ(m(0, 0), 4.0); // the free blocks keep their values
}

} // namespace
} // namespace flexgraph
