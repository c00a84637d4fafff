#pragma once
/// Assembles a symmetric sparse matrix (lower triangle, compressed columns)
/// without allocating once its pattern is known.
///
/// The first assembly records the sequence of (row, col) keys the components
/// write and builds the pattern from it, with a slot per key. Later assemblies
/// replay the sequence: each add stores its value by position, and `finish`
/// scatters the values into their slots in one pass. If the sequence differs
/// (contacts appeared, a constraint switched), the new keys are looked up in
/// the pattern; when one is missing the pattern grows to hold it (keeping its
/// keys, so that contact pairs that come and go soon stop changing it; a
/// pattern grown past twice the pass's keys is built afresh) and
/// `patternVersion()` changes, which tells linear solvers to redo the
/// symbolic analysis. Entries a pass does not write are zero. Sums happen in
/// a fixed order, so results are bitwise reproducible.
///
/// The DOF map (DofMap.h) eliminates the DOFs that are not free: fixed DOFs'
/// rows and columns are dropped, and each entry at a slave DOF is redirected
/// to its masters with the slave terms' coefficients, so the matrix built is
/// P^T H P. Eliminated DOFs keep a unit diagonal.
///
/// A whole assembled matrix (a step's mass and damping, constant over its
/// Newton iterations) is added by addLowerTriangle: through a slot plan kept
/// with the pattern, a product per entry, with no key to record or compare.

#include <cstdint>
#include <vector>

#include <Eigen/SparseCore>

#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/DofMap.h"

namespace flexgraph {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// y = A x for a symmetric A stored as its lower triangle (rows ascending in
/// each column, as Eigen keeps a compressed matrix); y is resized, and
/// nothing else is allocated.
void multiplySymmetricLower(const SparseMatrix& lower, const DofVector& x, DofVector& y);

class SparseAssembler final : public MatrixAccumulator {
public:
    /// Assembles through `map` (kept by reference: its coefficients are read
    /// at every add). A map of another structure rebuilds the pattern.
    void configure(const DofMap& map);
    /// Assembles with the DOFs of `fixedDofs` fixed and the others free.
    void configure(int size, const std::vector<std::uint8_t>& fixedDofs);

    void begin();
    void add(int row, int col, double value) override;
    void addBlock(int row, int col, const Mat3& block) override;
    /// Adds `value` to every diagonal entry of a free DOF (a regularising shift).
    /// Call between begin() and finish() or after finish().
    void addToDiagonal(const DofVector& values);
    /// Adds scale * A for the symmetric A that `source` assembled (finished,
    /// of this size), as add() would add its entries one by one: through the
    /// DOF map, with the coefficients current at finish(). The values are
    /// read at finish(), before this pass's own entries are summed, so
    /// `source` must stay alive and unchanged until then. Call between
    /// begin() and finish(); the sources, in order, are part of the pattern.
    void addLowerTriangle(const SparseAssembler& source, double scale);
    void finish();

    /// The lower triangle (with the diagonal) of the assembled matrix.
    const SparseMatrix& matrix() const { return matrix_; }
    /// Changes whenever the sparsity pattern is rebuilt.
    std::uint64_t patternVersion() const { return patternVersion_; }
    int size() const { return size_; }

    /// y = A x using the symmetric matrix stored as its lower triangle.
    void multiply(const DofVector& x, DofVector& y) const;

private:
    static std::uint64_t key(int row, int col) {
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(col)) << 32) | static_cast<std::uint32_t>(row);
    }
    /// How a pass whose key sequence differs from the pattern's fits it:
    /// every key has a slot already (the pattern is kept, and with it the
    /// linear solver's analysis), or the pattern grows to hold them (the
    /// present keys kept: contact pairs that come and go stop changing it),
    /// or it is built afresh.
    enum class PatternFit { Reused, Grow, Fresh };
    PatternFit fitIntoPattern();
    void rebuildPattern(bool keepPattern = false);
    /// Stores one entry of this pass. While the pass replays the pattern
    /// only the value is stored (its key is the pattern's).
    void record(int row, int col, double value) {
        const std::uint64_t k = key(row, col);
        const std::size_t i = cursor_++;
        if (matchesPattern_ && i < patternKeys_.size() && patternKeys_[i] == k) {
            values_[i] = value; // values_ holds at least the pattern's length
            return;
        }
        recordNew(i, k, value);
    }
    void recordNew(std::size_t i, std::uint64_t k, double value);
    /// Calls emit(row', col', rowTerm, colTerm) for each lower-triangle entry
    /// of P^T H P that H(row, col) lands on; a term is null where the DOF is
    /// free (coefficient 1), else the slave term whose coefficient scales it.
    template <class Emit>
    void forEachTarget(int row, int col, Emit&& emit) const;
    /// Calls visit(k, row', col', rowTerm, colTerm) for the targets of each
    /// entry k of a source's lower triangle and of its mirror.
    template <class Visit>
    void forEachSourceTarget(const SparseMatrix& lower, Visit&& visit) const;
    bool sourcesMatchPattern() const;
    /// values += each source's planned share, in the order they were added.
    void addSources(double* values) const;

    int size_ = 0;
    const DofMap* map_ = nullptr;
    std::uint64_t mapVersion_ = 0;
    DofMap ownMap_;                   ///< for configure(size, mask)
    std::vector<std::uint8_t> fixed_; ///< the mask ownMap_ was built from
    SparseMatrix matrix_;
    std::uint64_t patternVersion_ = 0;
    bool patternValid_ = false;

    // This pass: the keys (unless it replays the pattern) and values in call order.
    std::vector<std::uint64_t> keys_;
    std::vector<double> values_;
    std::size_t cursor_ = 0;
    std::size_t firstNew_ = 0; ///< the first key of this pass that differs from the pattern's
    bool matchesPattern_ = true;
    bool assembling_ = false;

    // The recorded pattern: expected keys and their slots in matrix_.
    std::vector<std::uint64_t> patternKeys_;
    std::vector<int> slots_;
    std::vector<int> diagonalSlots_;

    // Whole matrices added by addLowerTriangle: this pass's, the pattern's
    // (with the scale unused), and the pattern's plan, per source a range.
    struct SourceAdd {
        const SparseAssembler* source;
        std::uint64_t version; ///< the source's patternVersion()
        double scale;
    };
    struct PlanTerm {
        int sourceEntry; ///< index into the source matrix's values
        int slot;        ///< index into matrix_'s values
        int rowTerm;     ///< the DofMap term scaling it, or -1
        int colTerm;
    };
    std::vector<SourceAdd> sourceAdds_, patternSources_;
    std::vector<PlanTerm> plan_;
    std::vector<std::size_t> planBegin_; ///< source j's plan: [planBegin_[j], planBegin_[j + 1])
};

} // namespace flexgraph
