/// BTDLinearSolver: SOFA's direct solver for block-tridiagonal systems (a
/// chain of beams: each Rigid3 frame, 6 unknowns, coupled to its neighbours
/// only), by the block Thomas algorithm, A = L S L^T with L block unit lower
/// bidiagonal and S block diagonal:
///     S_0 = A_00,  L_i = A_i,i-1 S_i-1^-1,  S_i = A_ii - L_i A_i,i-1^T,
/// each S_i factorised by Eigen's 6 x 6 LDL^T (indefinite S_i are accepted
/// and reported, as by SparseLDLSolver). The order of the unknowns is the
/// scene's: a system with a coupling between blocks further apart (a ring of
/// beams, several beams sharing a solver, frames not listed along the beam)
/// is refused with an error naming the blocks, not factorised otherwise.

#include <cstdint>
#include <vector>

#include <Eigen/Cholesky>

#include "framework/core/Messages.h"
#include "framework/core/ObjectFactory.h"
#include "framework/solvers/LinearSolver.h"

namespace flexgraph {

namespace {

Rule<bool> onlyFalse(const char* why) {
    return {"false", [why](const bool& v) {
                return v ? std::string("must be false: ") + why : std::string();
            }};
}

class BTDLinearSolver final : public LinearSolver {
public:
    static constexpr int B = 6;
    using Block = Eigen::Matrix<double, B, B>;
    using BlockVector = Eigen::Matrix<double, B, 1>;

    Data<bool> d_verbose{this, "verbose", false, "report each factorisation (blocks, negative pivots)"};
    Data<unsigned> d_blockSize{this, "blockSize", 6,
                               "block size; must be 6: SOFA deduces it from the template (BTDMatrix6d)",
                               Rule<unsigned>{"6", [](const unsigned& v) {
                                                  return v == 6 ? std::string() : std::string("must be 6");
                                              }}};
    Data<bool> d_subpartSolve{this, "subpartSolve", false,
                              "SOFA's partial solve for constraint corrections; flexgraph solves the whole system",
                              onlyFalse("flexgraph has no partial solve (it serves SOFA's constraint corrections)")};
    Data<bool> d_showProblem{this, "showProblem", false, "SOFA's debug output of subpartSolve",
                             onlyFalse("it reports on subpartSolve, which flexgraph does not have")};
    Data<bool> d_verification{this, "verification", false, "SOFA's check of subpartSolve",
                              onlyFalse("it checks subpartSolve, which flexgraph does not have")};

    BTDLinearSolver() { addAlias(d_showProblem, "problem"); }

    bool needsPositiveDefinite() const override { return false; }

    Status factorize(const SparseMatrix& a, std::uint64_t patternVersion) override {
        ++factorizationCount_;
        lastMessage_.clear();
        if (patternVersion != analysedPattern_ || a.rows() != static_cast<long>(blocks_ * B)) {
            analyse(a);
            analysedPattern_ = patternVersion;
            ++analysisCount_;
        }
        gatherBlocks(a);
        int negative = 0;
        for (std::size_t i = 0; i < blocks_; ++i) {
            if (i > 0) {
                // W = S_i-1^-1 A_i,i-1^T; L_i = W^T; S_i -= A_i,i-1 W.
                const Block w = pivots_[i - 1].solve(below_[i].transpose());
                diagonal_[i].noalias() -= below_[i] * w;
                below_[i] = w.transpose();
            }
            pivots_[i].compute(diagonal_[i]);
            const auto d = pivots_[i].vectorD();
            if (pivots_[i].info() != Eigen::Success || !(d.array() != 0).all() || !d.allFinite()) {
                lastMessage_ = "zero pivot in block " + std::to_string(i) + " (rows " + std::to_string(B * i) + " to " +
                               std::to_string(B * i + B - 1) + ")";
                return Status::Singular;
            }
            negative += static_cast<int>((d.array() < 0).count());
        }
        if (negative > 0)
            lastMessage_ = "matrix is indefinite (" + std::to_string(negative) + " negative pivots)";
        if (d_verbose.value())
            messages::emit({Severity::Notice, location(), path(),
                            "factorised " + std::to_string(blocks_) + " blocks of 6, " + std::to_string(negative) +
                                " negative pivots"});
        return Status::Ok;
    }

    Status solve(const DofVector& b, DofVector& x) override {
        x.resize(b.size());
        for (std::size_t i = 0; i < blocks_; ++i) {
            BlockVector y = b.segment<B>(at(i));
            if (i > 0)
                y.noalias() -= below_[i] * x.segment<B>(at(i - 1));
            x.segment<B>(at(i)) = y;
        }
        for (std::size_t i = 0; i < blocks_; ++i)
            x.segment<B>(at(i)) = pivots_[i].solve(BlockVector(x.segment<B>(at(i))));
        for (std::size_t i = blocks_; i-- > 1;)
            x.segment<B>(at(i - 1)).noalias() -= below_[i].transpose() * x.segment<B>(at(i));
        return x.allFinite() ? Status::Ok : Status::Singular;
    }

private:
    static Eigen::Index at(std::size_t block) { return static_cast<Eigen::Index>(block) * B; }

    /// Checks that the pattern is block tridiagonal and sizes the blocks.
    void analyse(const SparseMatrix& a) {
        if (a.rows() % B != 0)
            throw SceneError(location(), path(),
                             "the system has " + std::to_string(a.rows()) +
                                 " unknowns, not a whole number of 6-unknown blocks (Rigid3 frames); "
                                 "BTDLinearSolver solves chains of Rigid3 frames only: use SparseLDLSolver");
        for (int col = 0; col < a.outerSize(); ++col)
            for (SparseMatrix::InnerIterator it(a, col); it; ++it)
                if (it.row() / B > col / B + 1)
                    throw SceneError(location(), path(),
                                     "the system is not block tridiagonal: block " + std::to_string(it.row() / B) +
                                         " is coupled to block " + std::to_string(col / B) +
                                         " (frames in the order of the states); BTDLinearSolver needs each frame "
                                         "coupled to its neighbours in that order only (one open chain of beams); "
                                         "use SparseLDLSolver");
        blocks_ = static_cast<std::size_t>(a.rows() / B);
        diagonal_.resize(blocks_);
        below_.resize(blocks_);
        pivots_.resize(blocks_);
    }

    /// A_ii (mirrored from the lower triangle) into diagonal_, A_i,i-1 into below_.
    void gatherBlocks(const SparseMatrix& a) {
        for (std::size_t i = 0; i < blocks_; ++i) {
            diagonal_[i].setZero();
            below_[i].setZero();
        }
        for (int col = 0; col < a.outerSize(); ++col)
            for (SparseMatrix::InnerIterator it(a, col); it; ++it) {
                const int row = static_cast<int>(it.row());
                const std::size_t i = static_cast<std::size_t>(row / B), j = static_cast<std::size_t>(col / B);
                if (i == j)
                    diagonal_[i](row % B, col % B) = diagonal_[i](col % B, row % B) = it.value();
                else
                    below_[i](row % B, col % B) = it.value();
            }
    }

    std::uint64_t analysedPattern_ = 0;
    std::size_t blocks_ = 0;
    std::vector<Block> diagonal_; ///< A_ii, then S_i
    std::vector<Block> below_;    ///< A_i,i-1, then L_i (below_[0] unused)
    std::vector<Eigen::LDLT<Block>> pivots_;
};

const bool registered = registerComponent<BTDLinearSolver>(
    {.tag = "BTDLinearSolver",
     .description = "Direct block-tridiagonal solver (block Thomas algorithm) for chains of Rigid3 frames",
     .templateName = "BTDMatrix6d",
     .templateAliases = {"BTDMatrix6", "BTDMatrix6f"}});

} // namespace
} // namespace flexgraph
