/// SparseLDLSolver: sparse LDL^T factorisation (Eigen's SimplicialLDLT).
/// Handles symmetric indefinite matrices with non-zero pivots, and reports
/// whether the matrix was positive definite. Orderings: METIS nested
/// dissection (the default here: on a 30k-DOF 3D lattice it factorises about
/// 8x faster than AMD, see docs/performance.md), AMD (SOFA's default), or none.
/// Banded systems (beams, rings of beams) are factorised in envelope storage
/// after a reverse Cuthill-McKee ordering instead (EnvelopeLDLT.h) when the
/// envelope is small, by default: the same factorisation without pivoting, to
/// round-off, about 4x faster on the paper's 252-DOF O-ring; in dense node
/// blocks of 6 (or 3) when the unknowns split so (BlockEnvelopeLDLT.h).

#include <iostream> // Eigen's MetisSupport uses std::cerr without including it
#include <variant>

#include <Eigen/MetisSupport>
#include <Eigen/SparseCholesky>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/solvers/BlockEnvelopeLDLT.h"
#include "framework/solvers/EnvelopeLDLT.h"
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
    Data<std::string> d_envelope{this, "envelope", "auto",
                                 "envelope (skyline) factorisation after reverse Cuthill-McKee, which ignores "
                                 "orderingMethod: 'auto' uses it when the envelope holds at most "
                                 "4 times the matrix's non-zeros (banded systems: beams, rings), 'always', "
                                 "or 'never' (flexgraph)",
                                 rules::oneOf({"auto", "always", "never"})};
    Data<bool> d_parallelInverseProduct{this, "parallelInverseProduct", false,
                                        "SOFA computes H A^-1 H^T's columns in parallel threads for its "
                                        "constraint corrections; the result is the same (flexgraph solves them "
                                        "in sequence)"};
    Data<bool> d_envelopeBlocks{this, "envelopeBlocks", true,
                                "factorise the envelope in dense 6 x 6 (else 3 x 3) blocks of consecutive "
                                "unknowns (Rigid3, Vec3 nodes) when their count divides so; the same "
                                "factorisation up to round-off, faster (flexgraph)"};

    /// f applied to the envelope factorisation in use (block size 6, 3 or 1);
    /// `self` is *this, const or not.
    template <class Self, class F>
    static decltype(auto) withEnvelope(Self& self, F&& f) {
        if (self.blockSize_ == 6)
            return f(self.blocks6_);
        if (self.blockSize_ == 3)
            return f(self.blocks3_);
        return f(self.envelope_);
    }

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
        if (reanalyse)
            useEnvelope_ = chooseEnvelope(a);
        if (useEnvelope_) {
            if (reanalyse) {
                analyseEnvelope(a);
                ++analysisCount_;
                analysedPattern_ = patternVersion;
            }
            if (!withEnvelope(*this, [&](auto& e) { return e.factorize(a); }))
                return Status::Singular;
            return withEnvelope(*this, [](const auto& e) { return e.allPivotsPositive(); }) ? Status::Ok : indefinite();
        }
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
        if (useEnvelope_) {
            withEnvelope(*this, [&](auto& e) { e.solve(b, x); });
            return x.allFinite() ? Status::Ok : Status::Singular;
        }
        std::visit([&](auto& solver) { x = solver.solve(b); }, solver_);
        return x.allFinite() ? Status::Ok : Status::Singular;
    }

private:
    /// Orders the envelope (no large allocation) and tells whether it pays.
    bool chooseEnvelope(const SparseMatrix& a) {
        const std::string& mode = d_envelope.value();
        if (mode == "never")
            return false;
        const std::size_t size = envelope_.order(a);
        return mode == "always" || size <= 4 * static_cast<std::size_t>(a.nonZeros());
    }

    /// The block size (6, 3, or 1: scalar) and its envelope storage.
    void analyseEnvelope(const SparseMatrix& a) {
        blockSize_ = !d_envelopeBlocks.value()       ? 1
                     : BlockEnvelopeLDLT<6>::fits(a) ? 6
                     : BlockEnvelopeLDLT<3>::fits(a) ? 3
                                                     : 1;
        if (blockSize_ == 6)
            blocks6_.analyzePattern(a);
        else if (blockSize_ == 3)
            blocks3_.analyzePattern(a);
        else
            envelope_.allocate(a);
    }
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
    bool useEnvelope_ = false;
    int blockSize_ = 1;
    EnvelopeLDLT envelope_;
    BlockEnvelopeLDLT<6> blocks6_;
    BlockEnvelopeLDLT<3> blocks3_;
    std::variant<AmdLdlt, MetisLdlt, NaturalLdlt> solver_;
};

const bool registered = registerComponent<SparseLDLSolver>(
    {.tag = "SparseLDLSolver",
     .description = "Direct sparse LDL^T solver (Eigen SimplicialLDLT); accepts indefinite matrices",
     .templateName = "CompressedRowSparseMatrixd",
     .aliases = {"EigenSimplicialLDLT", "AsyncSparseLDLSolver"}, // factorised synchronously: docs/scene-format.md
     .templateAliases = {"CompressedRowSparseMatrixMat3x3d", "CompressedRowSparseMatrixMat3x3",
                         "CompressedRowSparseMatrix"}});

} // namespace
} // namespace flexgraph
