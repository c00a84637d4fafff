// SparseAssembler: the lower triangle it assembles equals a dense assembly;
// replays keep the pattern; a changed sequence rebuilds it; fixed DOFs are
// eliminated; a whole matrix added by addLowerTriangle gives the bits of
// adding its entries one by one, through fixed and slave DOFs.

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

/// The reference for addLowerTriangle: a's entries one by one, both triangles.
void addEntryByEntry(const SparseMatrix& a, double scale, MatrixAccumulator& h) {
    for (int col = 0; col < a.outerSize(); ++col)
        for (SparseMatrix::InnerIterator it(a, col); it; ++it) {
            h.add(static_cast<int>(it.row()), col, scale * it.value());
            if (it.row() != col)
                h.add(col, static_cast<int>(it.row()), scale * it.value());
        }
}

/// 9 DOFs: 4 fixed, 7 a slave of 0 and 1 (coefficients 0.3, -0.6).
DofMap mapWithFixedAndSlave() {
    DofMap map;
    map.reset(9);
    map.fix(4);
    const int term = map.makeSlave(7, {0, 1});
    map.seal();
    map.setCoefficient(term, 0.3);
    map.setCoefficient(term + 1, -0.6);
    return map;
}

/// A source with a coupling (0, 6) that the pass's own entries lack (filled
/// in place: an assembler configured with a mask keeps a pointer to itself).
void fillSource(SparseAssembler& source) {
    source.configure(9, std::vector<std::uint8_t>(9, 0));
    source.begin();
    addPattern(source, 1.5, true);
    source.finish();
}

TEST(SparseAssembler, AddLowerTriangleGivesTheBitsOfEntryByEntry) {
    const DofMap map = mapWithFixedAndSlave();
    SparseAssembler source;
    fillSource(source);
    SparseAssembler planned, reference;
    planned.configure(map);
    reference.configure(map);
    for (int pass = 0; pass < 2; ++pass) { // the first builds the plan, the second replays it
        planned.begin();
        planned.addLowerTriangle(source, 0.7);
        addPattern(planned, 1.0, false);
        planned.finish();
        reference.begin();
        addEntryByEntry(source.matrix(), 0.7, reference);
        addPattern(reference, 1.0, false);
        reference.finish();
        EXPECT_EQ(full(planned), full(reference)) << "pass " << pass;
    }
    EXPECT_EQ(full(planned)(4, 4), 1.0); // fixed: unit diagonal
    EXPECT_NE(full(planned)(6, 0), 0.0); // the source's own coupling is in the pattern
}

TEST(SparseAssembler, AddLowerTriangleReadsTheSlaveCoefficientsAtFinish) {
    DofMap map = mapWithFixedAndSlave();
    SparseAssembler source;
    fillSource(source);
    SparseAssembler planned, reference;
    planned.configure(map);
    planned.begin();
    planned.addLowerTriangle(source, 1.0);
    planned.finish();
    const auto version = planned.patternVersion();
    map.setCoefficient(0, -2.0); // a grasp's linearisation moves on: same structure
    planned.begin();
    planned.addLowerTriangle(source, 1.0);
    planned.finish();
    EXPECT_EQ(planned.patternVersion(), version);
    reference.configure(map);
    reference.begin();
    addEntryByEntry(source.matrix(), 1.0, reference);
    reference.finish();
    EXPECT_EQ(full(planned), full(reference));
}

TEST(SparseAssembler, AddLowerTriangleRebuildsWhenTheSourcesChange) {
    SparseAssembler source;
    fillSource(source);
    SparseAssembler other;
    other.configure(9, std::vector<std::uint8_t>(9, 0));
    other.begin();
    addPattern(other, 1.0, false);
    other.finish();
    SparseAssembler h;
    h.configure(9, std::vector<std::uint8_t>(9, 0));
    h.begin();
    h.addLowerTriangle(source, 1.0);
    h.finish();
    const auto version = h.patternVersion();
    h.begin();
    h.addLowerTriangle(source, 2.0); // another scale: the same plan
    h.finish();
    EXPECT_EQ(h.patternVersion(), version);
    EXPECT_EQ(full(h), 2.0 * full(source));
    h.begin();
    h.addLowerTriangle(other, 1.0); // another source: another pattern
    h.finish();
    EXPECT_NE(h.patternVersion(), version);
    EXPECT_EQ(full(h), full(other));
}

TEST(SparseAssembler, AddLowerTriangleRefusesAnUnfinishedOrMismatchedSource) {
    SparseAssembler h, unfinished, smaller;
    h.configure(9, std::vector<std::uint8_t>(9, 0));
    unfinished.configure(9, std::vector<std::uint8_t>(9, 0));
    smaller.configure(6, std::vector<std::uint8_t>(6, 0));
    smaller.begin();
    smaller.finish();
    h.begin();
    unfinished.begin();
    EXPECT_THROW(h.addLowerTriangle(unfinished, 1.0), std::logic_error);
    EXPECT_THROW(h.addLowerTriangle(smaller, 1.0), std::logic_error);
    EXPECT_THROW(h.addLowerTriangle(h, 1.0), std::logic_error);
}

} // namespace
} // namespace flexgraph
