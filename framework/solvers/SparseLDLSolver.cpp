/// SparseLDLSolver: sparse LDL^T factorisation (Eigen's SimplicialLDLT).
/// Handles symmetric indefinite matrices with non-zero pivots, and reports
/// whether the matrix was positive definite. Orderings: METIS nested
/// dissection (the default here: on a 30k-DOF 3D lattice it factorises about
/// 8x faster than AMD, see docs/performance.md), AMD (SOFA's default), or none.

#include <iostream> // Eigen's MetisSupport uses std::cerr without including it
#include <variant>

#include <Eigen/MetisSupport>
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
                                    "ordering to use (AMDOrderingMethod, MetisOrderingMethod or "
                                    "NaturalOrderingMethod); default: one in this node, else METIS (SOFA: AMD; "
                                    "the solution is the same up to round-off, METIS is faster on 3D meshes)",
                                    "OrderingMethod"};
    Data<bool> d_precomputeSymbolic{this, "precomputeSymbolicDecomposition", true,
                                    "reuse the symbolic factorisation while the sparsity pattern holds"};

    void init(InitContext& ctx) override {
        OrderingMethod* ordering = l_ordering.get();
        if (ordering == nullptr)
            ordering = findInContext<OrderingMethod>(*node(), "ordering method");
        if (ordering != nullptr)
            ctx.require(*ordering);
        switch (ordering == nullptr ? OrderingMethod::Kind::Metis : ordering->kind()) {
        case OrderingMethod::Kind::Amd:
            solver_.emplace<AmdLdlt>();
            break;
        case OrderingMethod::Kind::Metis:
            solver_.emplace<MetisLdlt>();
            break;
        case OrderingMethod::Kind::Natural:
            solver_.emplace<NaturalLdlt>();
            break;
        }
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
        return std::visit(run, solver_);
    }

    Status solve(const DofVector& b, DofVector& x) override {
        std::visit([&](auto& solver) { x = solver.solve(b); }, solver_);
        return x.allFinite() ? Status::Ok : Status::Singular;
    }

private:
    Status indefinite() {
        // LDL^T solves indefinite systems; the Newton loop checks the
        // direction itself, so only record it.
        lastMessage_ = "matrix is indefinite (negative pivots)";
        return Status::Ok;
    }

    using AmdLdlt = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>;
    using MetisLdlt = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::MetisOrdering<int>>;
    using NaturalLdlt = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>;

    std::uint64_t analysedPattern_ = 0;
    std::variant<AmdLdlt, MetisLdlt, NaturalLdlt> solver_;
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
