#include "framework/solvers/EnvelopeLDLT.h"

#include <algorithm>
#include <cmath>

namespace flexgraph {

namespace {

/// sum_k x_k y_k over k < count, in four interleaved partial sums: the
/// additions of one sum wait on each other, four sums keep the pipeline full.
inline double dot(const double* x, const double* y, int count) {
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    int k = 0;
    for (; k + 4 <= count; k += 4) {
        s0 += x[k] * y[k];
        s1 += x[k + 1] * y[k + 1];
        s2 += x[k + 2] * y[k + 2];
        s3 += x[k + 3] * y[k + 3];
    }
    for (; k < count; ++k)
        s0 += x[k] * y[k];
    return (s0 + s1) + (s2 + s3);
}

} // namespace

void EnvelopeLDLT::adjacency(const SparseMatrix& a, std::vector<int>& start, std::vector<int>& neighbours) {
    const int n = static_cast<int>(a.cols());
    const int* outer = a.outerIndexPtr();
    const int* inner = a.innerIndexPtr();
    start.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int c = 0; c < n; ++c)
        for (int k = outer[c]; k < outer[c + 1]; ++k)
            if (inner[k] != c) {
                ++start[static_cast<std::size_t>(inner[k]) + 1];
                ++start[static_cast<std::size_t>(c) + 1];
            }
    for (int i = 0; i < n; ++i)
        start[i + 1] += start[i];
    neighbours.resize(static_cast<std::size_t>(start[n]));
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int c = 0; c < n; ++c)
        for (int k = outer[c]; k < outer[c + 1]; ++k)
            if (const int r = inner[k]; r != c) {
                neighbours[static_cast<std::size_t>(fill[r]++)] = c;
                neighbours[static_cast<std::size_t>(fill[c]++)] = r;
            }
}

std::vector<int> EnvelopeLDLT::reverseCuthillMcKee(const std::vector<int>& start, const std::vector<int>& neighbours) {
    const int n = static_cast<int>(start.size()) - 1;
    const auto degree = [&](int v) {
        return start[v + 1] - start[v];
    };
    std::vector<int> order, level(static_cast<std::size_t>(n), -1);
    order.reserve(static_cast<std::size_t>(n));
    std::vector<char> placed(static_cast<std::size_t>(n), 0);
    // Breadth-first from `root` over the unplaced nodes, neighbours by
    // increasing degree (ties by index); appends to `out`, returns the last level's first position.
    const auto bfs = [&](int root, std::vector<int>& out, std::vector<char>& seen) {
        const std::size_t begin = out.size();
        out.push_back(root);
        seen[static_cast<std::size_t>(root)] = 1;
        std::size_t lastLevel = begin;
        for (std::size_t head = begin, levelEnd = begin + 1; head < out.size(); ++head) {
            if (head == levelEnd) {
                lastLevel = head;
                levelEnd = out.size();
            }
            const std::size_t from = out.size();
            const int v = out[head];
            for (int k = start[v]; k < start[v + 1]; ++k)
                if (const int w = neighbours[static_cast<std::size_t>(k)]; !seen[static_cast<std::size_t>(w)]) {
                    seen[static_cast<std::size_t>(w)] = 1;
                    out.push_back(w);
                }
            std::sort(out.begin() + static_cast<long>(from), out.end(),
                      [&](int x, int y) { return degree(x) != degree(y) ? degree(x) < degree(y) : x < y; });
        }
        return lastLevel;
    };
    std::vector<int> trial;
    std::vector<char> seen;
    for (int s = 0; s < n; ++s) {
        if (placed[static_cast<std::size_t>(s)])
            continue;
        // A pseudo-peripheral root: restart from the lowest-degree node of
        // the last level while that deepens the search (George and Liu).
        int root = s;
        std::size_t depth = 0;
        for (int round = 0; round < 4; ++round) {
            trial.clear();
            seen = placed;
            const std::size_t last = bfs(root, trial, seen);
            int next = trial[last];
            for (std::size_t i = last; i < trial.size(); ++i)
                if (degree(trial[i]) < degree(next))
                    next = trial[i];
            if (round > 0 && last <= depth)
                break;
            depth = last;
            root = next;
        }
        bfs(root, order, placed);
    }
    std::reverse(order.begin(), order.end());
    return order;
}

std::size_t EnvelopeLDLT::envelopeOf(const SparseMatrix& a, const std::vector<int>& inverse, std::vector<int>* first) {
    const int n = static_cast<int>(a.cols());
    std::vector<int> f(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        f[i] = i;
    const int* outer = a.outerIndexPtr();
    const int* inner = a.innerIndexPtr();
    for (int c = 0; c < n; ++c)
        for (int k = outer[c]; k < outer[c + 1]; ++k) {
            const int r = inverse[static_cast<std::size_t>(inner[k])], q = inverse[static_cast<std::size_t>(c)];
            const int row = std::max(r, q), col = std::min(r, q);
            f[row] = std::min(f[row], col);
        }
    std::size_t size = 0;
    for (int i = 0; i < n; ++i)
        size += static_cast<std::size_t>(i - f[i]);
    if (first != nullptr)
        first->swap(f);
    return size;
}

std::size_t EnvelopeLDLT::order(const SparseMatrix& a) {
    n_ = static_cast<int>(a.cols());
    std::vector<int> start, neighbours;
    adjacency(a, start, neighbours);
    perm_ = reverseCuthillMcKee(start, neighbours);
    inverse_.assign(perm_.size(), 0);
    for (std::size_t i = 0; i < perm_.size(); ++i)
        inverse_[static_cast<std::size_t>(perm_[i])] = static_cast<int>(i);
    return envelopeOf(a, inverse_, &first_);
}

void EnvelopeLDLT::allocate(const SparseMatrix& a) {
    rowStart_.resize(static_cast<std::size_t>(n_) + 1);
    rowStart_[0] = 0;
    for (int i = 0; i < n_; ++i)
        rowStart_[i + 1] = rowStart_[i] + static_cast<std::size_t>(i - first_[i]);
    values_.assign(rowStart_[static_cast<std::size_t>(n_)], 0.0);
    lastRow_.resize(static_cast<std::size_t>(n_));
    for (int k = 0; k < n_; ++k)
        lastRow_[k] = k;
    for (int i = 0; i < n_; ++i)
        lastRow_[first_[i]] = std::max(lastRow_[first_[i]], i);
    for (int k = 1; k < n_; ++k)
        lastRow_[k] = std::max(lastRow_[k], lastRow_[k - 1]);
    d_.assign(static_cast<std::size_t>(n_), 0.0);
    inverseD_.assign(static_cast<std::size_t>(n_), 0.0);
    scaled_.assign(static_cast<std::size_t>(n_), 0.0);
    work_.assign(static_cast<std::size_t>(n_), 0.0);
    scratch_.assign(static_cast<std::size_t>(n_), 0.0);
    slots_.resize(static_cast<std::size_t>(a.nonZeros()));
    const int* outer = a.outerIndexPtr();
    const int* inner = a.innerIndexPtr();
    for (int c = 0; c < n_; ++c)
        for (int k = outer[c]; k < outer[c + 1]; ++k) {
            const int r = inverse_[static_cast<std::size_t>(inner[k])], q = inverse_[static_cast<std::size_t>(c)];
            const int row = std::max(r, q), col = std::min(r, q);
            slots_[static_cast<std::size_t>(k)] =
                row == col ? -1L - row
                           : static_cast<long>(rowStart_[row] + static_cast<std::size_t>(col - first_[row]));
        }
}

bool EnvelopeLDLT::factorize(const SparseMatrix& a) {
    std::fill(values_.begin(), values_.end(), 0.0);
    std::fill(d_.begin(), d_.end(), 0.0);
    const double* av = a.valuePtr();
    for (std::size_t k = 0; k < slots_.size(); ++k) {
        const long s = slots_[k];
        if (s < 0)
            d_[static_cast<std::size_t>(-1 - s)] += av[k];
        else
            values_[static_cast<std::size_t>(s)] += av[k];
    }
    // Right-looking: column k, once final, updates the rows below it. The
    // updates are independent multiply-adds along contiguous rows (no chain
    // of dependent sums, as in a row-by-row substitution).
    double* c = work_.data();
    for (int k = 0; k < n_; ++k) {
        const double dk = d_[k];
        if (!(dk != 0) || !std::isfinite(dk))
            return false;
        const double inverse = 1.0 / dk; // one division per column
        inverseD_[k] = inverse;          // and none in the solves
        const int last = lastRow_[k];
        for (int j = k + 1; j <= last; ++j) // c_j = A_jk, zero outside row j's envelope
            c[j] = first_[j] <= k ? values_[rowStart_[j] + static_cast<std::size_t>(k - first_[j])] : 0.0;
        for (int i = k + 1; i <= last; ++i) {
            const double ci = c[i];
            if (ci == 0)
                continue; // L_ik = 0 (or outside the envelope): nothing to update
            double* __restrict row = values_.data() + rowStart_[i] + static_cast<std::size_t>(k - first_[i]);
            const double* __restrict below = c + k; // c_j at below[j - k]
            const double l = ci * inverse;
            row[0] = l; // L_ik
            for (int j = 1; j < i - k; ++j)
                row[j] -= l * below[j]; // A_ij -= L_ik D_k L_jk, j = k+1 .. i-1
            d_[i] -= l * ci;
        }
    }
    return true;
}

bool EnvelopeLDLT::allPivotsPositive() const {
    return std::all_of(d_.begin(), d_.end(), [](double d) { return d > 0; });
}

void EnvelopeLDLT::solve(const DofVector& b, DofVector& x) {
    // L y = P b, then z = D^-1 y alongside (y stays for the later rows),
    // then L^T P x = z.
    double* y = scratch_.data();
    double* z = scaled_.data();
    for (int i = 0; i < n_; ++i) {
        const double* li = values_.data() + rowStart_[i];
        const double* yf = y + first_[i];
        y[i] = b[perm_[i]] - dot(li, yf, i - first_[i]);
        z[i] = y[i] * inverseD_[i];
    }
    for (int i = n_ - 1; i >= 0; --i) {
        const double* li = values_.data() + rowStart_[i];
        double* zf = z + first_[i];
        const double zi = z[i];
        for (int k = 0; k < i - first_[i]; ++k)
            zf[k] -= li[k] * zi;
    }
    x.resize(n_);
    for (int i = 0; i < n_; ++i)
        x[perm_[i]] = z[i];
}

} // namespace flexgraph
