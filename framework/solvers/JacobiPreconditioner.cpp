/// JacobiPreconditioner: M = diag(A), SOFA's diagonal preconditioner for
/// PCGLinearSolver. A zero row (a DOF nothing acts on) gets M_ii = 1, as in
/// CGLinearSolver; a non-positive diagonal with couplings is refused.

#include <cstdint>

#include "framework/core/ObjectFactory.h"
#include "framework/solvers/Preconditioner.h"

namespace flexgraph {

namespace {

class JacobiPreconditioner final : public Preconditioner {
public:
    Status factorize(const SparseMatrix& a, std::uint64_t) override {
        ++factorizationCount_;
        lastMessage_.clear();
        inverseDiagonal_ = a.diagonal();
        for (int i = 0; i < inverseDiagonal_.size(); ++i) {
            const double d = inverseDiagonal_[i];
            if (d == 0 && isolatedRow(a, i)) {
                inverseDiagonal_[i] = 1.0;
                continue;
            }
            if (!(d > 0)) {
                lastMessage_ = "non-positive diagonal at row " + std::to_string(i);
                return Status::NotPositiveDefinite;
            }
            inverseDiagonal_[i] = 1.0 / d;
        }
        return Status::Ok;
    }

    Status solve(const DofVector& b, DofVector& x) override {
        x = inverseDiagonal_.cwiseProduct(b);
        return Status::Ok;
    }

private:
    /// Whether row i of the symmetric matrix (lower triangle given) holds no
    /// non-zero; only asked for zero diagonals, so the scan is rare.
    static bool isolatedRow(const SparseMatrix& a, int i) {
        for (SparseMatrix::InnerIterator it(a, i); it; ++it)
            if (it.value() != 0)
                return false;
        for (int col = 0; col < i; ++col)
            for (SparseMatrix::InnerIterator it(a, col); it; ++it)
                if (it.row() == i && it.value() != 0)
                    return false;
        return true;
    }

    DofVector inverseDiagonal_;
};

const bool registered = registerComponent<JacobiPreconditioner>(
    {.tag = "JacobiPreconditioner",
     .description = "Diagonal (Jacobi) preconditioner M = diag(A), for PCGLinearSolver's preconditioner link",
     .templateName = "DiagonalMatrix",
     .templateAliases = {"DiagonalMatrixd", "FullVector", "CompressedRowSparseMatrixd"}});

} // namespace
} // namespace flexgraph
