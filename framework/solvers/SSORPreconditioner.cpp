/// SSORPreconditioner: symmetric successive over-relaxation, SOFA's `omega`,
///     M = 1 / (omega (2 - omega)) (D + omega L) D^-1 (D + omega L)^T,
/// with A = L + D + L^T. Applying M^-1 is a forward and a backward sweep over
/// the lower triangle, which is copied at factorisation (PCG may reuse a
/// stale M while the assembler's matrix already holds new values).

#include <cstdint>
#include <vector>

#include "framework/core/ObjectFactory.h"
#include "framework/solvers/Preconditioner.h"

namespace flexgraph {

namespace {

class SSORPreconditioner final : public Preconditioner {
public:
    Data<double> d_omega{this, "omega", 1.0, "relaxation factor, in (0, 2)",
                         Rule<double>{"in (0, 2)", [](const double& w) {
                                          return w > 0 && w < 2 ? std::string() : std::string("must be in (0, 2)");
                                      }}};

    Status factorize(const SparseMatrix& a, std::uint64_t) override {
        ++factorizationCount_;
        lastMessage_.clear();
        const int n = static_cast<int>(a.cols());
        start_.assign(a.outerIndexPtr(), a.outerIndexPtr() + n + 1);
        rows_.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
        values_.assign(a.valuePtr(), a.valuePtr() + a.nonZeros());
        diagonal_.resize(n);
        for (int j = 0; j < n; ++j) {
            double d = 0;
            for (int k = start_[j]; k < start_[j + 1]; ++k)
                if (rows_[k] == j)
                    d = values_[k];
            // A zero diagonal on an isolated DOF: M_jj = 1 (as Jacobi); the
            // sweeps then leave that entry as it is.
            if (d == 0 && columnIsZero(j))
                d = 1.0;
            if (!(d > 0)) {
                lastMessage_ = "non-positive diagonal at row " + std::to_string(j);
                return Status::NotPositiveDefinite;
            }
            diagonal_[j] = d;
        }
        return Status::Ok;
    }

    Status solve(const DofVector& b, DofVector& x) override {
        const double w = d_omega.value();
        const int n = static_cast<int>(diagonal_.size());
        x = b;
        // (D + w L) u = b, column by column.
        for (int j = 0; j < n; ++j) {
            x[j] /= diagonal_[j];
            for (int k = start_[j]; k < start_[j + 1]; ++k)
                if (rows_[k] > j)
                    x[rows_[k]] -= w * values_[k] * x[j];
        }
        // v = D u, then (D + w L^T) z = v, row j of L^T being column j of L.
        for (int j = n - 1; j >= 0; --j) {
            double s = diagonal_[j] * x[j];
            for (int k = start_[j]; k < start_[j + 1]; ++k)
                if (rows_[k] > j)
                    s -= w * values_[k] * x[rows_[k]];
            x[j] = s / diagonal_[j];
        }
        x *= w * (2 - w);
        return Status::Ok;
    }

private:
    /// Whether DOF j has no non-zero entry in the lower triangle copy.
    bool columnIsZero(int j) const {
        for (int k = start_[j]; k < start_[j + 1]; ++k)
            if (values_[k] != 0)
                return false;
        for (int c = 0; c < j; ++c)
            for (int k = start_[c]; k < start_[c + 1]; ++k)
                if (rows_[k] == j && values_[k] != 0)
                    return false;
        return true;
    }

    std::vector<int> start_, rows_;
    std::vector<double> values_;
    std::vector<double> diagonal_;
};

const bool registered = registerComponent<SSORPreconditioner>(
    {.tag = "SSORPreconditioner",
     .description = "Symmetric SOR preconditioner (omega), for PCGLinearSolver's preconditioner link",
     .templateName = "CompressedRowSparseMatrixd",
     .templateAliases = {"CompressedRowSparseMatrix", "CompressedRowSparseMatrixMat3x3d",
                         "CompressedRowSparseMatrixMat3x3", "SparseMatrix"}});

} // namespace
} // namespace flexgraph
