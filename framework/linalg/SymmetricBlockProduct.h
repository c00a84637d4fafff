#pragma once
/// y = A x for the symmetric matrices the assembler builds, by 3 x 3 blocks:
/// the product iterative solvers (CG, PCG) repeat tens of times per Newton
/// iteration.
///
/// A is given as its lower triangle in compressed columns (SparseAssembler).
/// update() copies it into the lower block triangle, each block a dense
/// column-major 3 x 3 (the diagonal blocks whole), with a scatter map kept
/// per pattern version. A product reads nine values per block index and
/// updates both y_I += B x_J and y_J += B^T x_I from one block, where the
/// scalar product does one index, two scattered updates and a branch per
/// entry. A size that is not a multiple of 3 takes the scalar product.
///
/// Large matrices are cut into parts of block columns, fixed by the pattern
/// alone; each part sums into its own vector, which the WorkerPool's threads
/// fill in parallel, and y adds the parts in order. The result is the same
/// for any thread count, and run after run.

#include <cstdint>
#include <vector>

#include "framework/linalg/SparseAssembler.h"

namespace flexgraph {

class SymmetricBlockProduct {
public:
    /// Takes A's values; its pattern is reanalysed when `patternVersion`
    /// differs from the last call's. A must stay alive for multiply() when
    /// its size is not a multiple of 3.
    void update(const SparseMatrix& lower, std::uint64_t patternVersion);
    /// y = A x; y is resized, and nothing else is allocated.
    void multiply(const DofVector& x, DofVector& y) const;

private:
    void analyse(const SparseMatrix& lower);
    /// The products of block columns [first, last) added into y.
    void addColumns(int first, int last, const DofVector& x, DofVector& y) const;

    const SparseMatrix* scalar_ = nullptr; ///< the fallback's matrix
    bool blocked_ = false;
    std::uint64_t version_ = 0;
    int blockCount_ = 0;
    std::vector<int> columnBegin_; ///< block column J: blocks [columnBegin_[J], columnBegin_[J + 1]), diagonal first
    std::vector<int> blockRow_;    ///< each block's block row I >= J
    std::vector<double> values_;   ///< 9 per block, column-major
    std::vector<int> destination_; ///< each scalar entry's index in values_
    std::vector<int> mirror_;      ///< its mirror's in a diagonal block, or -1
    std::vector<int> partBegin_;   ///< part p: block columns [partBegin_[p], partBegin_[p + 1])
    mutable std::vector<DofVector> partSums_; ///< each part's share of y (parts > 1)
};

} // namespace flexgraph
