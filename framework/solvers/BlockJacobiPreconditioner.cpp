/// BlockJacobiPreconditioner: M = the 3 x 3 diagonal blocks of A (SOFA's
/// BlockDiagonalMatrix3 template: consecutive DOFs in threes, a Vec3 point or
/// the translation or rotation of a Rigid3 frame), each inverted by Cholesky.

#include <cstdint>
#include <vector>

#include <Eigen/Cholesky>

#include "framework/core/ObjectFactory.h"
#include "framework/solvers/Preconditioner.h"

namespace flexgraph {

namespace {

class BlockJacobiPreconditioner final : public Preconditioner {
public:
    static constexpr int B = 3;
    using Block = Eigen::Matrix<double, B, B>;

    Status factorize(const SparseMatrix& a, std::uint64_t) override {
        ++factorizationCount_;
        lastMessage_.clear();
        if (a.rows() % B != 0) {
            lastMessage_ =
                "the system has " + std::to_string(a.rows()) + " unknowns, not a multiple of the block size 3";
            return Status::Singular;
        }
        const std::size_t blocks = static_cast<std::size_t>(a.rows() / B);
        inverses_.resize(blocks);
        for (Block& block : inverses_)
            block.setZero();
        gatherBlocks(a);
        for (std::size_t k = 0; k < blocks; ++k)
            if (!invert(inverses_[k], k))
                return Status::NotPositiveDefinite;
        return Status::Ok;
    }

    Status solve(const DofVector& b, DofVector& x) override {
        x.resize(b.size());
        for (std::size_t k = 0; k < inverses_.size(); ++k) {
            const Eigen::Index at = static_cast<Eigen::Index>(k) * B;
            x.segment<B>(at).noalias() = inverses_[k] * b.segment<B>(at);
        }
        return Status::Ok;
    }

private:
    /// The diagonal blocks from the lower triangle, mirrored.
    void gatherBlocks(const SparseMatrix& a) {
        for (int col = 0; col < a.outerSize(); ++col)
            for (SparseMatrix::InnerIterator it(a, col); it; ++it) {
                const int row = static_cast<int>(it.row());
                if (row / B != col / B)
                    continue;
                Block& block = inverses_[static_cast<std::size_t>(col / B)];
                block(row % B, col % B) = block(col % B, row % B) = it.value();
            }
    }

    /// Replaces block k by its inverse. A zero block (three DOFs nothing acts
    /// on) becomes the identity, as Jacobi's zero rows.
    bool invert(Block& block, std::size_t k) {
        if (block.isZero(0)) {
            block.setIdentity();
            return true;
        }
        const Eigen::LLT<Block> llt(block);
        if (llt.info() != Eigen::Success) {
            lastMessage_ = "diagonal block " + std::to_string(k) + " (rows " + std::to_string(B * k) + " to " +
                           std::to_string(B * k + B - 1) + ") is not positive definite";
            return false;
        }
        block = llt.solve(Block::Identity());
        return true;
    }

    std::vector<Block> inverses_;
};

const bool registered = registerComponent<BlockJacobiPreconditioner>(
    {.tag = "BlockJacobiPreconditioner",
     .description = "Block-diagonal (3 x 3) Jacobi preconditioner, for PCGLinearSolver's preconditioner link",
     .templateName = "BlockDiagonalMatrix3",
     .templateAliases = {"BlockDiagonal3", "BlockDiagonalMatrix3d"}});

} // namespace
} // namespace flexgraph
