/// CGLinearSolver: preconditioned conjugate gradient on the assembled matrix,
/// with SOFA's stopping rules: at most `iterations` steps, stop when
/// |r| / |b| <= tolerance, or when the curvature p^T A p falls to `threshold`
/// (the step would be meaningless).

#include <cmath>
#include <cstdint>
#include <vector>

#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/linalg/SymmetricBlockProduct.h"
#include "framework/solvers/LinearSolver.h"

namespace flexgraph {

namespace {

class CGLinearSolver final : public LinearSolver {
public:
    Data<unsigned> d_iterations{this, "iterations", 25, "maximum number of iterations", rules::positive<unsigned>()};
    Data<double> d_tolerance{this, "tolerance", 1e-5, "stop when |r| / |b| falls below this",
                             rules::positive<double>()};
    Data<double> d_threshold{this, "threshold", 1e-5,
                             "stop when the curvature p^T A p falls below this (breakdown guard)",
                             rules::positive<double>()};
    Data<bool> d_warmStart{this, "warmStart", false, "start from the previous solution"};
    Data<std::string> d_preconditioner{this, "preconditioner", "jacobi",
                                       "jacobi (diagonal) or none; flexgraph addition",
                                       rules::oneOf({"jacobi", "none"})};

    bool needsPositiveDefinite() const override { return true; }
    bool isFixedLinearOperator() const override { return false; }

    /// A row that is zero throughout (a DOF with no mass and nothing acting
    /// on it) keeps the matrix semi-definite, not indefinite: CG leaves that
    /// DOF where it is, as SOFA's CG does, and fails to converge only if a
    /// force acts there. A zero diagonal with off-diagonal entries, or a
    /// negative one, makes it indefinite.
    Status factorize(const SparseMatrix& a, std::uint64_t patternVersion) override {
        ++factorizationCount_;
        product_.update(a, patternVersion);
        inverseDiagonal_ = a.diagonal();
        markCoupledRows(a);
        const bool jacobi = d_preconditioner.value() == "jacobi";
        for (int i = 0; i < inverseDiagonal_.size(); ++i) {
            const double d = inverseDiagonal_[i];
            if (d == 0 && coupled_[static_cast<std::size_t>(i)] == 0) {
                inverseDiagonal_[i] = 1.0;
                continue;
            }
            if (!(d > 0)) {
                lastMessage_ = "non-positive diagonal at row " + std::to_string(i);
                return Status::NotPositiveDefinite;
            }
            inverseDiagonal_[i] = jacobi ? 1.0 / d : 1.0;
        }
        return Status::Ok;
    }

    Status solve(const DofVector& b, DofVector& x) override {
        if (!d_warmStart.value() || previous_.size() != b.size())
            x.setZero(b.size());
        else
            x = previous_;
        const double bNorm = b.norm();
        lastIterations_ = 0;
        lastMessage_.clear();
        if (bNorm == 0) {
            x.setZero(b.size());
            return Status::Ok;
        }
        product_.multiply(x, ap_);
        r_ = b - ap_;
        z_ = inverseDiagonal_.cwiseProduct(r_);
        p_ = z_;
        double rz = r_.dot(z_);
        Status status = Status::NotConverged;
        for (unsigned k = 0; k < d_iterations.value(); ++k) {
            if (r_.norm() <= d_tolerance.value() * bNorm) {
                status = Status::Ok;
                break;
            }
            product_.multiply(p_, ap_);
            const double curvature = p_.dot(ap_);
            if (curvature <= 0) {
                lastMessage_ = "negative curvature: matrix not positive definite";
                return Status::NotPositiveDefinite;
            }
            if (curvature <= d_threshold.value())
                break;
            const double alpha = rz / curvature;
            x += alpha * p_;
            r_ -= alpha * ap_;
            z_ = inverseDiagonal_.cwiseProduct(r_);
            const double rzNext = r_.dot(z_);
            p_ = z_ + (rzNext / rz) * p_;
            rz = rzNext;
            ++lastIterations_;
        }
        if (r_.norm() <= d_tolerance.value() * bNorm)
            status = Status::Ok;
        previous_ = x;
        lastRelativeResidual_ = r_.norm() / bNorm;
        return status;
    }

    std::string lastMessage() const override {
        if (!lastMessage_.empty())
            return lastMessage_;
        return "CG stopped after " + std::to_string(lastIterations_) +
               " iterations at |r|/|b| = " + text::formatDouble(lastRelativeResidual_);
    }

private:
    /// coupled_[i] = 1 when row i holds a non-zero off-diagonal entry.
    void markCoupledRows(const SparseMatrix& a) {
        coupled_.assign(static_cast<std::size_t>(a.rows()), 0);
        for (int col = 0; col < a.outerSize(); ++col)
            for (SparseMatrix::InnerIterator it(a, col); it; ++it)
                if (it.row() != it.col() && it.value() != 0)
                    coupled_[static_cast<std::size_t>(it.row())] = coupled_[static_cast<std::size_t>(it.col())] = 1;
    }

    SymmetricBlockProduct product_; ///< A as factorised: its products
    std::vector<std::uint8_t> coupled_;
    DofVector inverseDiagonal_, r_, z_, p_, ap_, previous_;
    unsigned lastIterations_ = 0;
    double lastRelativeResidual_ = 0;
};

const bool registered = registerComponent<CGLinearSolver>(
    {.tag = "CGLinearSolver",
     .description = "Jacobi-preconditioned conjugate gradient on the assembled matrix",
     .templateName = "CompressedRowSparseMatrixd",
     .aliases = {"CGSolver", "ConjugateGradient"},
     .templateAliases = {"GraphScattered", "SparseMatrix", "CompressedRowSparseMatrix",
                         "CompressedRowSparseMatrixMat3x3d", "CompressedRowSparseMatrixMat3x3"}});

} // namespace
} // namespace flexgraph
