#pragma once
/// A linear solver for the symmetric systems of Newton steps, A x = b, with A
/// given as its lower triangle (SparseAssembler). A solver keeps its symbolic
/// analysis while the assembler's pattern version is unchanged.

#include <cstdint>
#include <string>

#include "framework/core/Component.h"
#include "framework/linalg/SparseAssembler.h"

namespace flexgraph {

class LinearSolver : public Component {
public:
    enum class Status { Ok, NotPositiveDefinite, Singular, NotConverged };

    /// Prepares to solve with A; redoes the analysis when the pattern changed.
    virtual Status factorize(const SparseMatrix& lowerA, std::uint64_t patternVersion) = 0;
    /// Solves A x = b with the last factorised A. x holds a start guess for iterative solvers.
    virtual Status solve(const DofVector& b, DofVector& x) = 0;
    /// True when factorize fails on matrices that are not positive definite.
    virtual bool needsPositiveDefinite() const = 0;
    /// Whether solve applies one fixed linear operator to b (a factorisation,
    /// a preconditioner), as PCGLinearSolver needs of its preconditioner; an
    /// iterative solver's result depends on b through its stopping test.
    virtual bool isFixedLinearOperator() const { return true; }

    /// What went wrong in the last call, for reports (composed on demand, so
    /// that a solve that merely stops early allocates nothing).
    virtual std::string lastMessage() const { return lastMessage_; }
    /// Statistics for reports and benchmarks.
    int analysisCount() const { return analysisCount_; }
    int factorizationCount() const { return factorizationCount_; }

protected:
    std::string lastMessage_;
    int analysisCount_ = 0;
    int factorizationCount_ = 0;
};

const char* toString(LinearSolver::Status s);

} // namespace flexgraph
