/// CholmodSolver: supernodal sparse Cholesky factorisation (SuiteSparse
/// CHOLMOD, on top of the system BLAS: OpenBLAS on Debian). Fastest direct
/// solver for large positive definite systems; reports matrices that are not
/// positive definite so that Newton regularises them.

#include <cstring>

#include <suitesparse/cholmod.h>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/solvers/BlasThreads.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/solvers/OrderingMethod.h"

namespace flexgraph {

namespace {

class CholmodSolver final : public LinearSolver {
public:
    Data<std::string> d_method{this, "method", "supernodal",
                               "CHOLMOD factorisation: supernodal (BLAS-3 blocks) or simplicial",
                               rules::oneOf({"supernodal", "simplicial"})};
    Link<OrderingMethod> l_ordering{this, "orderingMethod",
                                    "ordering (AMD, Metis or Natural); default: one in this node, "
                                    "else CHOLMOD's own choice (the better of AMD and METIS)",
                                    "OrderingMethod"};

    CholmodSolver() { cholmod_start(&common_); }
    ~CholmodSolver() override {
        freeFactor();
        if (x_ != nullptr)
            cholmod_free_dense(&x_, &common_);
        if (y_ != nullptr)
            cholmod_free_dense(&y_, &common_);
        if (e_ != nullptr)
            cholmod_free_dense(&e_, &common_);
        cholmod_finish(&common_);
    }

    void init(InitContext& ctx) override {
        useSingleThreadedBlas(); // results independent of the thread count (BlasThreads.h)
        OrderingMethod* ordering = l_ordering.get();
        if (ordering == nullptr)
            ordering = findInContext<OrderingMethod>(*node(), "ordering method");
        if (ordering != nullptr) {
            ctx.require(*ordering);
            common_.nmethods = 1;
            common_.method[0].ordering = orderingCode(ordering->kind());
            common_.postorder = ordering->kind() != OrderingMethod::Kind::Natural;
        }
        common_.supernodal = d_method.value() == "supernodal" ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
        common_.print = 0;
        // Errors come back as status codes; do not let CHOLMOD print them.
        common_.error_handler = nullptr;
    }

    bool needsPositiveDefinite() const override { return true; }

    Status factorize(const SparseMatrix& a, std::uint64_t patternVersion) override {
        ++factorizationCount_;
        view_ = viewOf(a);
        if (factor_ == nullptr || patternVersion != analysedPattern_) {
            freeFactor();
            factor_ = cholmod_analyze(&view_, &common_);
            ++analysisCount_;
            analysedPattern_ = patternVersion;
            if (factor_ == nullptr || common_.status < CHOLMOD_OK) {
                lastMessage_ = "CHOLMOD analysis failed (status " + std::to_string(common_.status) + ")";
                freeFactor();
                return Status::Singular;
            }
        }
        cholmod_factorize(&view_, factor_, &common_);
        if (common_.status == CHOLMOD_NOT_POSDEF || factor_->minor < factor_->n) {
            lastMessage_ = "matrix not positive definite at column " + std::to_string(factor_->minor);
            return Status::NotPositiveDefinite;
        }
        if (common_.status < CHOLMOD_OK) {
            lastMessage_ = "CHOLMOD factorisation failed (status " + std::to_string(common_.status) + ")";
            return Status::Singular;
        }
        return Status::Ok;
    }

    Status solve(const DofVector& b, DofVector& x) override {
        cholmod_dense bView{};
        bView.nrow = static_cast<size_t>(b.size());
        bView.ncol = 1;
        bView.nzmax = bView.nrow;
        bView.d = bView.nrow;
        bView.x = const_cast<double*>(b.data());
        bView.xtype = CHOLMOD_REAL;
        bView.dtype = CHOLMOD_DOUBLE;
        // solve2 reuses x_, y_, e_ between calls: no allocation once sized.
        if (!cholmod_solve2(CHOLMOD_A, factor_, &bView, nullptr, &x_, nullptr, &y_, &e_, &common_))
            return Status::Singular;
        x.resize(b.size());
        std::memcpy(x.data(), x_->x, sizeof(double) * static_cast<size_t>(b.size()));
        return x.allFinite() ? Status::Ok : Status::Singular;
    }

private:
    static int orderingCode(OrderingMethod::Kind kind) {
        switch (kind) {
        case OrderingMethod::Kind::Amd:
            return CHOLMOD_AMD;
        case OrderingMethod::Kind::Metis:
            return CHOLMOD_METIS;
        case OrderingMethod::Kind::Natural:
            return CHOLMOD_NATURAL;
        }
        return CHOLMOD_AMD;
    }

    static cholmod_sparse viewOf(const SparseMatrix& a) {
        cholmod_sparse v{};
        v.nrow = static_cast<size_t>(a.rows());
        v.ncol = static_cast<size_t>(a.cols());
        v.nzmax = static_cast<size_t>(a.nonZeros());
        v.p = const_cast<int*>(a.outerIndexPtr());
        v.i = const_cast<int*>(a.innerIndexPtr());
        v.x = const_cast<double*>(a.valuePtr());
        v.stype = -1; // lower triangle stored
        v.itype = CHOLMOD_INT;
        v.xtype = CHOLMOD_REAL;
        v.dtype = CHOLMOD_DOUBLE;
        v.sorted = 1;
        v.packed = 1;
        return v;
    }

    void freeFactor() {
        if (factor_ != nullptr)
            cholmod_free_factor(&factor_, &common_);
        factor_ = nullptr;
    }

    cholmod_common common_{};
    cholmod_sparse view_{};
    cholmod_factor* factor_ = nullptr;
    cholmod_dense* x_ = nullptr;
    cholmod_dense* y_ = nullptr;
    cholmod_dense* e_ = nullptr;
    std::uint64_t analysedPattern_ = 0;
};

const bool registered = registerComponent<CholmodSolver>(
    {.tag = "CholmodSolver",
     .description = "Direct sparse Cholesky solver (SuiteSparse CHOLMOD, supernodal with OpenBLAS)",
     .aliases = {"EigenCholmodSupernodalLLT"},
     .templateAliases = {"CompressedRowSparseMatrixd", "CompressedRowSparseMatrixMat3x3d"}});

} // namespace
} // namespace flexgraph
