#pragma once
/// LDL^T of a symmetric sparse matrix in envelope (profile, "skyline")
/// storage, after a reverse Cuthill-McKee ordering: row i of L is stored
/// densely from its first non-zero column f_i to the diagonal, and no fill
/// falls outside that envelope. The factorisation is right-looking: once
/// column k is final, D_k = A_kk, L_ik = A_ik / D_k, and every row i below
/// it is updated along its contiguous stretch of columns,
///     A_ij -= L_ik A_jk  (k < j < i),   A_ii -= L_ik A_ik.
/// For banded systems (a beam, a ring of beams: half-bandwidth ~3 nodes) the
/// profile is a few times the matrix's non-zeros and this is several times
/// faster than a simplicial sparse factorisation, whose cost is index
/// chasing; for 3D meshes the profile grows as n^(5/3) and it is not.
/// Like Eigen's SimplicialLDLT: no pivoting, D may be negative (indefinite A),
/// a zero pivot fails.

#include <cstdint>
#include <vector>

#include "framework/linalg/SparseAssembler.h"

namespace flexgraph {

class EnvelopeLDLT {
public:
    /// The ordering and the envelope of the pattern of `lower` (its lower
    /// triangle, diagonal included, compressed columns): order, then allocate.
    void analyzePattern(const SparseMatrix& lower) {
        order(lower);
        allocate(lower);
    }
    /// The reverse Cuthill-McKee ordering of the pattern; returns the size of
    /// the envelope (entries below the diagonal), without allocating it, so
    /// that a caller can decide whether this factorisation pays.
    std::size_t order(const SparseMatrix& lower);
    /// The envelope storage for the ordered pattern.
    void allocate(const SparseMatrix& lower);
    /// Factorises a matrix with the analysed pattern; false on a zero (or
    /// non-finite) pivot.
    bool factorize(const SparseMatrix& lower);
    /// x = A^-1 b with the last factorisation (x is resized).
    void solve(const DofVector& b, DofVector& x);

    /// The ordering of the last order() call: perm[new] = old.
    const std::vector<int>& permutation() const { return perm_; }
    /// D in the permuted order.
    const std::vector<double>& diagonal() const { return d_; }
    bool allPivotsPositive() const;
    /// Entries of L's envelope (below the diagonal).
    std::size_t envelopeSize() const { return values_.size(); }

private:
    /// Row-oriented symmetric adjacency of the pattern, without the diagonal.
    static void adjacency(const SparseMatrix& lower, std::vector<int>& start, std::vector<int>& neighbours);
    /// perm[new] = old, reverse Cuthill-McKee from a pseudo-peripheral node in each component.
    static std::vector<int> reverseCuthillMcKee(const std::vector<int>& start, const std::vector<int>& neighbours);
    static std::size_t envelopeOf(const SparseMatrix& lower, const std::vector<int>& inverse, std::vector<int>* first);

    int n_ = 0;
    std::vector<int> perm_, inverse_;   ///< perm_[new] = old, inverse_[old] = new
    std::vector<int> first_;            ///< f_i per permuted row
    std::vector<int> lastRow_;          ///< per column k: the last row whose envelope reaches k (>= k)
    std::vector<std::size_t> rowStart_; ///< row i's entries at values_[rowStart_[i] + (k - f_i)]
    std::vector<long> slots_;           ///< per non-zero of A: its place in values_, or -1 - i for D_i
    std::vector<double> values_, d_;
    std::vector<double> inverseD_; ///< 1 / D_i, so that solves multiply
    std::vector<double> work_;     ///< column k of the matrix being factorised, A_jk
    std::vector<double> scratch_;  ///< the permuted right-hand side
    std::vector<double> scaled_;   ///< D^-1 L^-1 P b during a solve
};

} // namespace flexgraph
