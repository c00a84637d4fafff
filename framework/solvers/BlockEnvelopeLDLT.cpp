#include "framework/solvers/BlockEnvelopeLDLT.h"

#include <algorithm>
#include <cmath>

#include "framework/solvers/EnvelopeLDLT.h"

namespace flexgraph {

namespace {

/// X := X S^-1 for S = F d F^T (F unit lower, strictly below the diagonal
/// of the column-major block `f`; 1/d in `inverseD`), by columns of X:
/// W F^T = X, W d^-1, then Z F = W d^-1. Each column update is a
/// multiply-add over a contiguous column of B.
template <int B>
void multiplyByInverse(double* x, const double* f, const double* inverseD) {
    for (int c = 0; c < B; ++c) {
        for (int k = 0; k < c; ++k)
            for (int r = 0; r < B; ++r)
                x[r + B * c] -= x[r + B * k] * f[c + B * k];
    }
    for (int c = 0; c < B; ++c)
        for (int r = 0; r < B; ++r)
            x[r + B * c] *= inverseD[c];
    for (int c = B - 1; c >= 0; --c)
        for (int k = c + 1; k < B; ++k)
            for (int r = 0; r < B; ++r)
                x[r + B * c] -= x[r + B * k] * f[k + B * c];
}

/// v := S^-1 v for S = F d F^T as above.
template <int B>
void solveDiagonal(double* v, const double* f, const double* inverseD) {
    for (int i = 0; i < B; ++i)
        for (int k = 0; k < i; ++k)
            v[i] -= f[i + B * k] * v[k];
    for (int i = 0; i < B; ++i)
        v[i] *= inverseD[i];
    for (int i = B - 1; i >= 0; --i)
        for (int k = i + 1; k < B; ++k)
            v[i] -= f[k + B * i] * v[k];
}

} // namespace

template <int B>
std::vector<int> BlockEnvelopeLDLT<B>::orderNodes(const SparseMatrix& a) {
    const int n = static_cast<int>(a.cols());
    const int* outer = a.outerIndexPtr();
    const int* inner = a.innerIndexPtr();
    // The node graph, ordered as EnvelopeLDLT orders a scalar pattern.
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<std::size_t>(a.nonZeros() + nodes_));
    for (int i = 0; i < nodes_; ++i)
        entries.emplace_back(i, i, 1.0);
    for (int c = 0; c < n; ++c)
        for (int k = outer[c]; k < outer[c + 1]; ++k) {
            const int r = inner[k] / B, q = c / B;
            entries.emplace_back(std::max(r, q), std::min(r, q), 1.0);
        }
    SparseMatrix pattern(nodes_, nodes_);
    pattern.setFromTriplets(entries.begin(), entries.end());
    EnvelopeLDLT ordering;
    ordering.order(pattern);
    perm_ = ordering.permutation();
    std::vector<int> inverse(perm_.size());
    for (std::size_t i = 0; i < perm_.size(); ++i)
        inverse[static_cast<std::size_t>(perm_[i])] = static_cast<int>(i);
    return inverse;
}

template <int B>
void BlockEnvelopeLDLT<B>::analyzePattern(const SparseMatrix& a) {
    const int n = static_cast<int>(a.cols());
    nodes_ = n / B;
    const std::vector<int> inverse = orderNodes(a);
    const int* outer = a.outerIndexPtr();
    const int* inner = a.innerIndexPtr();
    first_.resize(static_cast<std::size_t>(nodes_));
    for (int i = 0; i < nodes_; ++i)
        first_[i] = i;
    for (int c = 0; c < n; ++c)
        for (int k = outer[c]; k < outer[c + 1]; ++k) {
            const int r = inverse[inner[k] / B], q = inverse[c / B];
            first_[std::max(r, q)] = std::min(first_[std::max(r, q)], std::min(r, q));
        }
    rowStart_.assign(static_cast<std::size_t>(nodes_) + 1, 0);
    int longest = 0;
    for (int i = 0; i < nodes_; ++i) {
        rowStart_[i + 1] = rowStart_[i] + static_cast<std::size_t>(i - first_[i]);
        longest = std::max(longest, i - first_[i]);
    }
    lower_.assign(BB * rowStart_.back(), 0.0);
    diag_.assign(static_cast<std::size_t>(BB * nodes_), 0.0);
    inverseD_.assign(static_cast<std::size_t>(n), 0.0);
    row_.assign(static_cast<std::size_t>(BB * std::max(longest, 1)), 0.0);
    scratch_.assign(static_cast<std::size_t>(n), 0.0);
    slots_.resize(static_cast<std::size_t>(a.nonZeros()));
    for (int c = 0; c < n; ++c)
        for (int k = outer[c]; k < outer[c + 1]; ++k) {
            const int r = inner[k], R = inverse[r / B], C = inverse[c / B];
            const int lr = r % B, lc = c % B;
            long slot;
            if (R == C) // the same node: r >= c, so (lr, lc) is in the lower triangle
                slot = -1L - (BB * R + lr + B * lc);
            else if (R > C)
                slot = static_cast<long>(BB * (rowStart_[R] + static_cast<std::size_t>(C - first_[R]))) + lr + B * lc;
            else
                slot = static_cast<long>(BB * (rowStart_[C] + static_cast<std::size_t>(R - first_[C]))) + lc + B * lr;
            slots_[static_cast<std::size_t>(k)] = slot;
        }
}

template <int B>
bool BlockEnvelopeLDLT<B>::factorize(const SparseMatrix& a) {
    std::fill(lower_.begin(), lower_.end(), 0.0);
    std::fill(diag_.begin(), diag_.end(), 0.0);
    const double* av = a.valuePtr();
    for (std::size_t k = 0; k < slots_.size(); ++k) {
        const long s = slots_[k];
        if (s < 0)
            diag_[static_cast<std::size_t>(-1 - s)] += av[k];
        else
            lower_[static_cast<std::size_t>(s)] += av[k];
    }
    for (int i = 0; i < nodes_; ++i)
        if (!factorizeRow(i))
            return false;
    return true;
}

template <int B>
bool BlockEnvelopeLDLT<B>::factorizeRow(int i) {
    using Block = Eigen::Matrix<double, B, B>;
    using Map = Eigen::Map<Block>;
    using ConstMap = Eigen::Map<const Block>;
    const int f = first_[i];
    double* rowL = lower_.data() + BB * rowStart_[i];
    Map s(diag_.data() + BB * i); // the lower triangle of A_II, then S_I
    for (int j = f; j < i; ++j) {
        Map u(row_.data() + BB * (j - f));
        Map l(rowL + BB * (j - f));
        u = l; // A_IJ
        const int fj = first_[j];
        const double* rowJ = lower_.data() + BB * rowStart_[j];
        for (int k = std::max(f, fj); k < j; ++k)
            u.noalias() -= ConstMap(row_.data() + BB * (k - f)) * ConstMap(rowJ + BB * (k - fj)).transpose();
        l = u;
        multiplyByInverse<B>(l.data(), diag_.data() + BB * j, inverseD_.data() + B * j);
        s.noalias() -= u * l.transpose(); // only its lower triangle is read
    }
    // S_I = F d F^T in place: F below the diagonal, d on it.
    double w[B];
    for (int c = 0; c < B; ++c) {
        for (int k = 0; k < c; ++k)
            w[k] = s(c, k) * s(k, k);
        double d = s(c, c);
        for (int k = 0; k < c; ++k)
            d -= s(c, k) * w[k];
        if (!(d != 0) || !std::isfinite(d))
            return false;
        s(c, c) = d;
        const double inverse = 1.0 / d;
        inverseD_[static_cast<std::size_t>(B * i + c)] = inverse;
        for (int r = c + 1; r < B; ++r) {
            double v = s(r, c);
            for (int k = 0; k < c; ++k)
                v -= s(r, k) * w[k];
            s(r, c) = v * inverse;
        }
    }
    return true;
}

template <int B>
bool BlockEnvelopeLDLT<B>::allPivotsPositive() const {
    return std::all_of(inverseD_.begin(), inverseD_.end(), [](double d) { return d > 0; });
}

template <int B>
void BlockEnvelopeLDLT<B>::solve(const DofVector& b, DofVector& x) {
    using Vector = Eigen::Matrix<double, B, 1>;
    using Block = Eigen::Matrix<double, B, B>;
    double* y = scratch_.data();
    for (int i = 0; i < nodes_; ++i)
        for (int r = 0; r < B; ++r)
            y[B * i + r] = b[B * perm_[i] + r];
    // L y = P b, then z = S^-1 y block by block.
    for (int i = 0; i < nodes_; ++i) {
        Eigen::Map<Vector> yi(y + B * i);
        const double* rowL = lower_.data() + BB * rowStart_[i];
        for (int j = first_[i]; j < i; ++j)
            yi.noalias() -= Eigen::Map<const Block>(rowL + BB * (j - first_[i])) * Eigen::Map<const Vector>(y + B * j);
    }
    for (int i = 0; i < nodes_; ++i)
        solveDiagonal<B>(y + B * i, diag_.data() + BB * i, inverseD_.data() + B * i);
    // L^T P x = z, pushing each solved block into the rows above it.
    for (int i = nodes_ - 1; i >= 0; --i) {
        const Eigen::Map<const Vector> xi(y + B * i);
        const double* rowL = lower_.data() + BB * rowStart_[i];
        for (int j = first_[i]; j < i; ++j)
            Eigen::Map<Vector>(y + B * j).noalias() -=
                Eigen::Map<const Block>(rowL + BB * (j - first_[i])).transpose() * xi;
    }
    x.resize(B * nodes_);
    for (int i = 0; i < nodes_; ++i)
        for (int r = 0; r < B; ++r)
            x[B * perm_[i] + r] = y[B * i + r];
}

template class BlockEnvelopeLDLT<3>;
template class BlockEnvelopeLDLT<6>;

} // namespace flexgraph
