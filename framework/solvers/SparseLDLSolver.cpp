/// SparseLDLSolver: sparse LDL^T factorisation (Eigen's SimplicialLDLT).
/// Handles symmetric indefinite matrices with non-zero pivots, and reports
/// whether the matrix was positive definite.

#include <memory>

#include <Eigen/SparseCholesky>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/solvers/OrderingMethod.h"

namespace flexgraph {

namespace {

class SparseLDLSolver final : public LinearSolver {
public:
    Link<OrderingMethod> l_ordering{this, "orderingMethod",
                                    "ordering to use (AMDOrderingMethod or NaturalOrderingMethod); "
                                    "default: one in this node, else AMD",
                                    "OrderingMethod"};
    Data<bool> d_precomputeSymbolic{this, "precomputeSymbolicDecomposition", true,
                                    "reuse the symbolic factorisation while the sparsity pattern holds"};

    void init(InitContext& ctx) override {
        OrderingMethod* ordering = l_ordering.get();
        if (ordering == nullptr)
            ordering = findInContext<OrderingMethod>(*node(), "ordering method");
        if (ordering != nullptr)
            ctx.require(*ordering);
        natural_ = ordering != nullptr && ordering->kind() == OrderingMethod::Kind::Natural;
    }

    bool needsPositiveDefinite() const override { return false; }

    Status factorize(const SparseMatrix& a, std::uint64_t patternVersion) override {
        ++factorizationCount_;
        const bool reanalyse = patternVersion != analysedPattern_ || !d_precomputeSymbolic.value();
        const auto run = [&](auto& solver) {
            if (reanalyse) {
                solver.analyzePattern(a);
                ++analysisCount_;
                analysedPattern_ = patternVersion;
            }
            solver.factorize(a);
            if (solver.info() != Eigen::Success)
                return Status::Singular;
            return (solver.vectorD().array() > 0).all() ? Status::Ok : indefinite();
        };
        return natural_ ? run(naturalSolver_) : run(amdSolver_);
    }

    Status solve(const DofVector& b, DofVector& x) override {
        if (natural_)
            x = naturalSolver_.solve(b);
        else
            x = amdSolver_.solve(b);
        return x.allFinite() ? Status::Ok : Status::Singular;
    }

private:
    Status indefinite() {
        // LDL^T solves indefinite systems; the Newton loop checks the
        // direction itself, so only record it.
        lastMessage_ = "matrix is indefinite (negative pivots)";
        return Status::Ok;
    }

    bool natural_ = false;
    std::uint64_t analysedPattern_ = 0;
    Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> amdSolver_;
    Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> naturalSolver_;
};

const bool registered = registerComponent<SparseLDLSolver>(
    {.tag = "SparseLDLSolver",
     .description = "Direct sparse LDL^T solver (Eigen SimplicialLDLT); accepts indefinite matrices",
     .templateName = "CompressedRowSparseMatrixd",
     .aliases = {"EigenSimplicialLDLT"},
     .templateAliases = {"CompressedRowSparseMatrixMat3x3d", "CompressedRowSparseMatrixMat3x3",
                         "CompressedRowSparseMatrix"}});

} // namespace
} // namespace flexgraph
