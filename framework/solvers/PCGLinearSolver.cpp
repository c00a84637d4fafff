#include "framework/solvers/PCGLinearSolver.h"

#include <cmath>

#include "framework/core/Messages.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"

namespace flexgraph {

PCGLinearSolver::PCGLinearSolver() {
    addAlias(l_preconditioner, "preconditioners"); // SOFA's older name
}

void PCGLinearSolver::chooseUpdateStep(InitContext& ctx) {
    PreconditionedMatrixFreeSystem* system = l_linearSystem.get();
    if (system == nullptr) // only this node's: it configures this solver, not a subtree
        for (const auto& c : node()->components())
            if (auto* s = dynamic_cast<PreconditionedMatrixFreeSystem*>(c.get())) {
                if (system != nullptr)
                    throw ComponentError("node " + node()->path() +
                                         " has more than one PreconditionedMatrixFreeSystem; choose one with "
                                         "'linearSystem'");
                system = s;
            }
    updateStep_ = d_updateStep.value();
    if (system == nullptr)
        return;
    if (d_updateStep.isSet())
        throw ComponentError("both update_step and " + system->path() +
                             ".assemblingRate set the preconditioner's refresh rate; keep one (SOFA v25: "
                             "assemblingRate)");
    ctx.require(*system);
    updateStep_ = system->d_assemblingRate.value();
}

void PCGLinearSolver::init(InitContext& ctx) {
    chooseUpdateStep(ctx);
    LinearSolver* m = l_preconditioner.get();
    usePreconditioner_ = m != nullptr && d_usePreconditioner.value();
    if (m == nullptr)
        return;
    if (m == this)
        throw ComponentError("'preconditioner' names this solver itself");
    // CG needs one fixed SPD operator M^-1: an inner iterative solve stops on
    // a test that depends on its right-hand side, so its result is not linear
    // in r and the outer iteration loses its conjugacy (and could recurse).
    if (!m->isFixedLinearOperator())
        throw ComponentError("'preconditioner' names " + m->path() + " (" + m->tag() +
                             "), an iterative solver; a preconditioner must apply one fixed linear operator: "
                             "a direct solver (SparseLDLSolver, CholmodSolver, BTDLinearSolver) or a "
                             "JacobiPreconditioner, BlockJacobiPreconditioner or SSORPreconditioner");
    ctx.require(*m);
}

LinearSolver::Status PCGLinearSolver::refreshPreconditioner(const SparseMatrix& a, std::uint64_t patternVersion) {
    LinearSolver& m = *l_preconditioner.get();
    const Status s = m.factorize(a, patternVersion);
    ++refreshes_;
    solvesSinceRefresh_ = 1;
    factorised_ = s == Status::Ok;
    factorCount_ = m.factorizationCount();
    factorPattern_ = patternVersion;
    factorSize_ = a.rows();
    if (s != Status::Ok)
        lastMessage_ = "preconditioner " + m.path() + ": " + toString(s) + " (" + m.lastMessage() + ")";
    return s == Status::Ok ? s : Status::NotPositiveDefinite;
}

LinearSolver::Status PCGLinearSolver::factorize(const SparseMatrix& a, std::uint64_t patternVersion) {
    ++factorizationCount_;
    product_.update(a, patternVersion);
    lastMessage_.clear();
    if (!usePreconditioner_)
        return Status::Ok;
    // A factor of another pattern or size does not even apply to r.
    // Nor does one that another user of the preconditioner (a second PCG, an
    // ODE solver linked to it) has replaced since.
    if (!factorised_ || factorPattern_ != patternVersion || factorSize_ != a.rows() ||
        l_preconditioner.get()->factorizationCount() != factorCount_)
        return refreshPreconditioner(a, patternVersion);
    if (!d_buildPreconditioner.value())
        return Status::Ok;
    if (solvesSinceRefresh_ >= updateStep_)
        return refreshPreconditioner(a, patternVersion);
    ++solvesSinceRefresh_;
    return Status::Ok;
}

bool PCGLinearSolver::applyPreconditioner(const DofVector& r, DofVector& z) {
    if (!usePreconditioner_) {
        z = r;
        return true;
    }
    LinearSolver& m = *l_preconditioner.get();
    if (m.solve(r, z) == Status::Ok)
        return true;
    lastMessage_ = "preconditioner " + m.path() + " failed: " + m.lastMessage();
    return false;
}

LinearSolver::Status PCGLinearSolver::solve(const DofVector& b, DofVector& x) {
    x.setZero(b.size());
    lastIterations_ = 0;
    lastRatio_ = 0;
    lastMessage_.clear();
    r_ = b;
    if (!applyPreconditioner(r_, z_))
        return Status::Singular;
    double rz = r_.dot(z_);
    const double reference = rz; // b.M^-1 b, as x starts at 0
    if (reference == 0)
        return Status::Ok; // b = 0 (M SPD): x = 0 is exact
    if (!(reference > 0)) {
        lastMessage_ = "the preconditioner is not positive definite (b.M^-1 b = " + text::formatDouble(reference) + ")";
        return Status::NotPositiveDefinite;
    }
    const double target = d_tolerance.value() * reference;
    p_ = z_;
    while (lastIterations_ < d_iterations.value() && rz > target) {
        product_.multiply(p_, ap_);
        const double curvature = p_.dot(ap_);
        if (!(curvature > 0)) {
            lastMessage_ =
                "non-positive curvature p.Ap = " + text::formatDouble(curvature) + ": matrix not positive definite";
            return Status::NotPositiveDefinite;
        }
        const double alpha = rz / curvature;
        x += alpha * p_;
        r_ -= alpha * ap_;
        if (!applyPreconditioner(r_, z_))
            return Status::Singular;
        const double rzNext = r_.dot(z_);
        if (!(rzNext >= 0)) {
            lastMessage_ = "the preconditioner is not positive definite (r.M^-1 r < 0)";
            return Status::NotPositiveDefinite;
        }
        p_ = z_ + (rzNext / rz) * p_;
        rz = rzNext;
        ++lastIterations_;
    }
    lastRatio_ = rz / reference;
    if (d_printLog.value()) // SOFA's printLog: the iterations of each solve
        messages::emit({Severity::Notice, location(), path(), lastMessage()});
    return rz <= target ? Status::Ok : Status::NotConverged;
}

std::string PCGLinearSolver::lastMessage() const {
    if (!lastMessage_.empty())
        return lastMessage_;
    return "PCG stopped after " + std::to_string(lastIterations_) +
           " iterations at r.M^-1 r / b.M^-1 b = " + text::formatDouble(lastRatio_);
}

namespace {

const bool registered = registerComponent<PCGLinearSolver>(
    {.tag = "PCGLinearSolver",
     .description = "Preconditioned conjugate gradient; the preconditioner is another linear solver, by link",
     .templateName = "GraphScattered",
     .aliases = {"ShewchukPCGLinearSolver"},
     .templateAliases = {"CompressedRowSparseMatrixd", "CompressedRowSparseMatrix", "CompressedRowSparseMatrixMat3x3d",
                         "CompressedRowSparseMatrixMat3x3", "SparseMatrix"}});

} // namespace
} // namespace flexgraph
