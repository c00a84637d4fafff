/// SOFA's other direct linear solvers, on Eigen's factorisations of the
/// Newton system A x = b (A symmetric, given as its lower triangle):
///   EigenSimplicialLLT  sparse Cholesky (Eigen's SimplicialLLT): A must be
///                       positive definite (Newton then regularises, as with
///                       CholmodSolver);
///   EigenSparseLU       sparse LU with partial pivoting (Eigen's SparseLU) of
///                       the whole matrix: any non-singular A;
///   SVDLinearSolver     the singular value decomposition of the dense A
///                       (Eigen's BDCSVD), singular values below
///                       minSingularValue dropped (SOFA's absolute threshold):
///                       a least-squares solution of ill-conditioned systems.
/// The sparse two take the OrderingMethod in their node (AMD, METIS, Natural;
/// default: AMD for LLT as SOFA, COLAMD for LU as SOFA) and keep the symbolic
/// analysis while the pattern holds. The dense SVD is refused above 2 000
/// unknowns (32 MB and O(n^3) work, about 9 s, per factorisation).

#include <iostream> // Eigen's MetisSupport uses std::cerr without including it
#include <limits>
#include <variant>

#include <Eigen/MetisSupport>
#include <Eigen/SVD>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include "framework/core/Messages.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/solvers/OrderingMethod.h"

namespace flexgraph {

namespace {

/// The ordering in this node, if any (initialised).
OrderingMethod* orderingInContext(InitContext& ctx, const Component& self, const Link<OrderingMethod>& link) {
    OrderingMethod* ordering = link.get();
    if (ordering == nullptr)
        ordering = findInContext<OrderingMethod>(*self.node(), "ordering method");
    if (ordering != nullptr)
        ctx.require(*ordering);
    return ordering;
}

/// A with both triangles, from its lower one.
SparseMatrix symmetricFromLower(const SparseMatrix& lower) {
    return lower.selfadjointView<Eigen::Lower>();
}

/// Makes `solver` the Eigen solver `Solver<Ordering>` of the ordering `kind`.
template <template <class> class Solver, class Variant>
void emplaceOrdered(Variant& solver, OrderingMethod::Kind kind) {
    switch (kind) {
    case OrderingMethod::Kind::Amd:
        solver.template emplace<Solver<Eigen::AMDOrdering<int>>>();
        break;
    case OrderingMethod::Kind::Metis:
        solver.template emplace<Solver<Eigen::MetisOrdering<int>>>();
        break;
    case OrderingMethod::Kind::Natural:
        solver.template emplace<Solver<Eigen::NaturalOrdering<int>>>();
        break;
    }
}

/// Factorises `a` with the Eigen solver held in `solver`, redoing the
/// symbolic analysis only when the pattern changed; returns Eigen's info.
template <class Variant>
Eigen::ComputationInfo analyseAndFactorize(Variant& solver, const SparseMatrix& a, std::uint64_t patternVersion,
                                           std::uint64_t& analysedPattern, int& analysisCount) {
    return std::visit(
        [&](auto& s) {
            if (patternVersion != analysedPattern) {
                s.analyzePattern(a);
                ++analysisCount;
                analysedPattern = patternVersion;
            }
            s.factorize(a);
            return s.info();
        },
        solver);
}

/// x = A^-1 b with the factorisation held in `solver`.
template <class Variant>
LinearSolver::Status solveWith(Variant& solver, const DofVector& b, DofVector& x) {
    std::visit([&](auto& s) { x = s.solve(b); }, solver);
    return x.allFinite() ? LinearSolver::Status::Ok : LinearSolver::Status::Singular;
}

class EigenSimplicialLLT final : public LinearSolver {
public:
    Link<OrderingMethod> l_ordering{this, "orderingMethod",
                                    "ordering (AMD, Metis or Natural); default: one in this node, else AMD",
                                    "OrderingMethod"};

    void init(InitContext& ctx) override {
        const OrderingMethod* ordering = orderingInContext(ctx, *this, l_ordering);
        emplaceOrdered<Llt>(solver_, ordering == nullptr ? OrderingMethod::Kind::Amd : ordering->kind());
    }
    bool needsPositiveDefinite() const override { return true; }

    Status factorize(const SparseMatrix& a, std::uint64_t patternVersion) override {
        ++factorizationCount_;
        const Eigen::ComputationInfo info =
            analyseAndFactorize(solver_, a, patternVersion, analysedPattern_, analysisCount_);
        if (info == Eigen::NumericalIssue) {
            lastMessage_ = "matrix not positive definite (Cholesky)";
            return Status::NotPositiveDefinite;
        }
        return info == Eigen::Success ? Status::Ok : Status::Singular;
    }
    Status solve(const DofVector& b, DofVector& x) override { return solveWith(solver_, b, x); }

private:
    template <class Ordering>
    using Llt = Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower, Ordering>;

    std::uint64_t analysedPattern_ = 0;
    std::variant<Llt<Eigen::AMDOrdering<int>>, Llt<Eigen::MetisOrdering<int>>, Llt<Eigen::NaturalOrdering<int>>>
        solver_;
};

class EigenSparseLU final : public LinearSolver {
public:
    Link<OrderingMethod> l_ordering{this, "orderingMethod",
                                    "ordering (AMD, Metis or Natural); default: one in this node, else COLAMD "
                                    "(Eigen's and SOFA's)",
                                    "OrderingMethod"};

    void init(InitContext& ctx) override {
        const OrderingMethod* ordering = orderingInContext(ctx, *this, l_ordering);
        if (ordering == nullptr) {
            solver_.emplace<Lu<Eigen::COLAMDOrdering<int>>>();
            return;
        }
        emplaceOrdered<Lu>(solver_, ordering->kind());
    }
    bool needsPositiveDefinite() const override { return false; }

    Status factorize(const SparseMatrix& lower, std::uint64_t patternVersion) override {
        ++factorizationCount_;
        full_ = symmetricFromLower(lower);
        if (analyseAndFactorize(solver_, full_, patternVersion, analysedPattern_, analysisCount_) != Eigen::Success) {
            lastMessage_ =
                std::visit([](auto& solver) { return "sparse LU failed: " + solver.lastErrorMessage(); }, solver_);
            return Status::Singular;
        }
        return Status::Ok;
    }
    Status solve(const DofVector& b, DofVector& x) override { return solveWith(solver_, b, x); }

private:
    template <class Ordering>
    using Lu = Eigen::SparseLU<SparseMatrix, Ordering>;

    SparseMatrix full_;
    std::uint64_t analysedPattern_ = 0;
    std::variant<Lu<Eigen::COLAMDOrdering<int>>, Lu<Eigen::AMDOrdering<int>>, Lu<Eigen::MetisOrdering<int>>,
                 Lu<Eigen::NaturalOrdering<int>>>
        solver_;
};

class SVDLinearSolver final : public LinearSolver {
public:
    static constexpr int maxUnknowns = 2000;

    Data<double> d_minSingularValue{this, "minSingularValue", 1e-6,
                                    "singular values below this are taken as 0 (SOFA's absolute threshold)",
                                    rules::nonNegative<double>()};
    Data<bool> d_verbose{this, "verbose", false, "SOFA: print the matrices; no effect (noted)"};
    Data<double> d_conditionNumber{
        this, "conditionNumber",
        0.0,  "the last factorised matrix's condition number, largest / smallest singular value",
        {},   BaseData::Kind::Output};

    void init(InitContext& ctx) override {
        if (d_verbose.value())
            ctx.diagnostics().notice(location(), path(), "verbose has no effect: flexgraph prints no matrices");
    }
    bool needsPositiveDefinite() const override { return false; }

    Status factorize(const SparseMatrix& lower, std::uint64_t) override {
        ++factorizationCount_;
        if (lower.rows() > maxUnknowns) {
            lastMessage_ = "the dense SVD is limited to " + std::to_string(maxUnknowns) +
                           " unknowns; this system has " + std::to_string(lower.rows()) +
                           ": use SparseLDLSolver or CholmodSolver";
            if (!sizeReported_) // the Newton solve reports its own failure; say why, once
                messages::emit({Severity::Error, location(), path(), lastMessage_});
            sizeReported_ = true;
            return Status::Singular;
        }
        svd_.compute(Eigen::MatrixXd(symmetricFromLower(lower)), Eigen::ComputeThinU | Eigen::ComputeThinV);
        const auto& s = svd_.singularValues();
        if (s.size() == 0 || !(s[0] > 0) || !s.allFinite()) {
            lastMessage_ = "the matrix is zero or not finite";
            return Status::Singular;
        }
        svd_.setThreshold(d_minSingularValue.value() / s[0]); // Eigen's threshold is relative to the largest
        d_conditionNumber.setValue(s[s.size() - 1] > 0 ? s[0] / s[s.size() - 1]
                                                       : std::numeric_limits<double>::infinity());
        return Status::Ok;
    }
    Status solve(const DofVector& b, DofVector& x) override {
        x = svd_.solve(b);
        return x.allFinite() ? Status::Ok : Status::Singular;
    }

private:
    Eigen::BDCSVD<Eigen::MatrixXd> svd_;
    bool sizeReported_ = false;
};

const bool registered =
    registerComponent<EigenSimplicialLLT>(
        {.tag = "EigenSimplicialLLT",
         .description = "Direct sparse Cholesky solver (Eigen SimplicialLLT) for positive definite systems",
         .templateName = "CompressedRowSparseMatrixd",
         .templateAliases = {"CompressedRowSparseMatrixMat3x3d", "CompressedRowSparseMatrixMat3x3",
                             "CompressedRowSparseMatrix"}}) &&
    registerComponent<EigenSparseLU>(
        {.tag = "EigenSparseLU",
         .description = "Direct sparse LU solver with partial pivoting (Eigen SparseLU)",
         .templateName = "CompressedRowSparseMatrixd",
         .templateAliases = {"CompressedRowSparseMatrixMat3x3d", "CompressedRowSparseMatrixMat3x3",
                             "CompressedRowSparseMatrix"}}) &&
    registerComponent<SVDLinearSolver>(
        {.tag = "SVDLinearSolver",
         .description = "Dense SVD solver (Eigen BDCSVD) for small, ill-conditioned systems: least squares",
         .templateName = "FullMatrix",
         .templateAliases = {"CompressedRowSparseMatrixMat3x3d", "CompressedRowSparseMatrixMat3x3",
                             "CompressedRowSparseMatrix", "CompressedRowSparseMatrixd", "FullMatrixd"}});

} // namespace
} // namespace flexgraph
