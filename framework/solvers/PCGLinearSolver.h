#pragma once
/// PCGLinearSolver: SOFA's preconditioned conjugate gradient on the assembled
/// matrix. The preconditioner M^-1 is another linear solver of the scene named
/// by the `preconditioner` link (a direct solver such as SparseLDLSolver or
/// CholmodSolver, or a Preconditioner: JacobiPreconditioner,
/// BlockJacobiPreconditioner, SSORPreconditioner). It is factorised at the
/// first Newton solve and then every `update_step` solves (SOFA's rule, with
/// build_precond), and whenever the matrix pattern changes or another user of
/// the preconditioner factorised it; in between the stale factor is reused.
/// Stopping rule, on squared norms as in SOFA:
///     r.z <= tolerance * b.z0,   z = M^-1 r,  z0 = M^-1 b   (x starts at 0),
/// i.e. |r|^2 / |b|^2 <= tolerance without preconditioner (SOFA's rule
/// exactly); with one, SOFA compares r.z with tolerance * b.b, which is not
/// invariant under a scaling of A (docs/linear-solvers.md).

#include <cstdint>

#include "framework/linalg/SymmetricBlockProduct.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/solvers/PreconditionedMatrixFreeSystem.h"

namespace flexgraph {

class PCGLinearSolver final : public LinearSolver {
public:
    Data<unsigned> d_iterations{this, "iterations", 25, "maximum number of iterations", rules::positive<unsigned>()};
    Data<double> d_tolerance{this, "tolerance", 1e-5,
                             "stop when r.M^-1 r <= tolerance * b.M^-1 b (|r|^2/|b|^2 without preconditioner; "
                             "SOFA: tolerance * b.b)",
                             rules::positive<double>()};
    Data<bool> d_usePreconditioner{this, "use_precond", true,
                                   "use the preconditioner (false: plain conjugate gradient)"};
    Link<LinearSolver> l_preconditioner{this, "preconditioner",
                                        "linear solver applied as M^-1 (a direct solver or a preconditioner); "
                                        "none: plain conjugate gradient",
                                        "LinearSolver"};
    Data<unsigned> d_updateStep{this, "update_step", 1,
                                "refactorise the preconditioner every this many Newton solves (reused in between); "
                                "SOFA v25 sets it as a PreconditionedMatrixFreeSystem's assemblingRate",
                                rules::positive<unsigned>()};
    Link<PreconditionedMatrixFreeSystem> l_linearSystem{
        this, "linearSystem",
        "a PreconditionedMatrixFreeSystem whose assemblingRate replaces update_step; default: the one in this "
        "node, if any",
        "PreconditionedMatrixFreeSystem"};
    Data<bool> d_buildPreconditioner{this, "build_precond", true,
                                     "refactorise the preconditioner every update_step solves; false: only at "
                                     "the first solve (and when the matrix pattern changes)"};

    PCGLinearSolver();

    void init(InitContext& ctx) override;
    bool needsPositiveDefinite() const override { return true; }
    bool isFixedLinearOperator() const override { return false; }
    Status factorize(const SparseMatrix& lowerA, std::uint64_t patternVersion) override;
    Status solve(const DofVector& b, DofVector& x) override;
    std::string lastMessage() const override;

    /// The preconditioner in use (nullptr: plain CG); bound after init.
    LinearSolver* preconditioner() const { return usePreconditioner_ ? l_preconditioner.get() : nullptr; }
    /// Iterations of the last solve, and how many times the preconditioner was factorised.
    unsigned lastIterations() const { return lastIterations_; }
    int preconditionerRefreshes() const { return refreshes_; }

private:
    /// z = M^-1 r (z = r without preconditioner); false if the preconditioner failed.
    bool applyPreconditioner(const DofVector& r, DofVector& z);
    Status refreshPreconditioner(const SparseMatrix& a, std::uint64_t patternVersion);
    /// updateStep_ from update_step or from the PreconditionedMatrixFreeSystem.
    void chooseUpdateStep(InitContext& ctx);

    SymmetricBlockProduct product_; ///< A as factorised: its products
    unsigned updateStep_ = 1;       ///< update_step, or the linked system's assemblingRate
    bool usePreconditioner_ = false;
    bool factorised_ = false;         ///< the preconditioner holds a factor
    std::uint64_t factorPattern_ = 0; ///< pattern version of that factor
    long factorSize_ = -1;            ///< matrix size of that factor
    int factorCount_ = -1;            ///< the preconditioner's factorizationCount() after it
    unsigned solvesSinceRefresh_ = 0; ///< SOFA's next_refresh_step
    int refreshes_ = 0;
    DofVector r_, z_, p_, ap_;
    unsigned lastIterations_ = 0;
    double lastRatio_ = 0;
};

} // namespace flexgraph
