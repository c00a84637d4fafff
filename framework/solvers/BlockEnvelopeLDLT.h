#pragma once
/// LDL^T of a symmetric sparse matrix whose unknowns come in consecutive
/// groups of B (B = 6: a Rigid3 node's translation and rotation; B = 3: a
/// Vec3 node), in block envelope storage after a reverse Cuthill-McKee
/// ordering of the node graph. The same factorisation as EnvelopeLDLT (no
/// pivoting, D may be negative, a zero pivot fails), in dense B x B blocks,
/// A = L S L^T with L block unit lower and S block diagonal, each S_I
/// factorised as L_I d_I L_I^T (so that the pivots are the scalar LDL^T's):
///     U_IJ = A_IJ - sum_{K<J} U_IK L_JK^T,   L_IJ = U_IJ S_J^-1,
///     S_I  = A_II - sum_{J<I} U_IJ L_IJ^T     (row by row, Crout).
/// On the paper's O-ring (42 Rigid3 nodes, a ring of beams) the scalar
/// envelope's rows are about 13 entries long, so its cost is loop overhead;
/// fixed-size 6 x 6 blocks turn it into unrolled multiply-adds.

#include <cstdint>
#include <vector>

#include "framework/linalg/SparseAssembler.h"

namespace flexgraph {

template <int B>
class BlockEnvelopeLDLT {
public:
    /// Whether a matrix of this size splits into blocks of B.
    static bool fits(const SparseMatrix& lower) { return lower.cols() > 0 && lower.cols() % B == 0; }
    /// The node ordering and the block envelope of the pattern of `lower`
    /// (its lower triangle, diagonal included, compressed columns; fits()).
    void analyzePattern(const SparseMatrix& lower);
    /// Factorises a matrix with the analysed pattern; false on a zero (or
    /// non-finite) pivot.
    bool factorize(const SparseMatrix& lower);
    /// x = A^-1 b with the last factorisation (x is resized).
    void solve(const DofVector& b, DofVector& x);
    bool allPivotsPositive() const;
    /// Blocks of L's envelope (below the diagonal).
    std::size_t envelopeBlocks() const { return rowStart_.empty() ? 0 : rowStart_.back(); }

private:
    static constexpr int BB = B * B;
    /// perm_ by reverse Cuthill-McKee on the node graph of `lower`; returns
    /// its inverse (old node -> new).
    std::vector<int> orderNodes(const SparseMatrix& lower);
    /// One row of blocks: U_IJ into row_, L_IJ into lower_, S_I factorised.
    bool factorizeRow(int i);

    int nodes_ = 0;
    std::vector<int> perm_;             ///< perm_[new] = old node
    std::vector<int> first_;            ///< F_I per permuted block row
    std::vector<std::size_t> rowStart_; ///< block (I, J) at lower_[BB (rowStart_[I] + J - F_I)]
    std::vector<long> slots_;           ///< per non-zero of A: its place in lower_, or -1 - its place in diag_
    std::vector<double> lower_;         ///< L_IJ, column-major B x B blocks
    std::vector<double> diag_;          ///< A_II, then L_I (strictly lower) and d_I (diagonal)
    std::vector<double> inverseD_;      ///< 1 / d, per unknown (permuted)
    std::vector<double> row_;           ///< U_IJ of the row being factorised
    std::vector<double> scratch_;       ///< the permuted right-hand side, then solution
};

extern template class BlockEnvelopeLDLT<3>;
extern template class BlockEnvelopeLDLT<6>;

} // namespace flexgraph
