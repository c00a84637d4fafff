#include "framework/linalg/SparseAssembler.h"

#include <algorithm>
#include <stdexcept>

namespace flexgraph {

void SparseAssembler::configure(int size, const std::vector<std::uint8_t>& fixedDofs) {
    if (static_cast<int>(fixedDofs.size()) != size)
        throw std::logic_error("SparseAssembler: fixed-DOF mask has the wrong size");
    if (size != size_ || fixedDofs != fixed_) {
        size_ = size;
        fixed_ = fixedDofs;
        patternValid_ = false;
    }
}

void SparseAssembler::begin() {
    cursor_ = 0;
    matchesPattern_ = patternValid_;
    assembling_ = true;
}

void SparseAssembler::add(int row, int col, double value) {
    if (row < col || fixed_[row] || fixed_[col])
        return; // upper triangle (stored by symmetry) or an eliminated DOF
    const std::uint64_t k = key(row, col);
    if (cursor_ == keys_.size()) {
        keys_.push_back(k);
        values_.push_back(value);
    } else {
        keys_[cursor_] = k;
        values_[cursor_] = value;
    }
    if (matchesPattern_ && (cursor_ >= patternKeys_.size() || patternKeys_[cursor_] != k))
        matchesPattern_ = false;
    ++cursor_;
}

void SparseAssembler::addBlock(int row, int col, const Mat3& block) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            add(row + r, col + c, block(r, c));
}

void SparseAssembler::finish() {
    if (!matchesPattern_ || cursor_ != patternKeys_.size())
        rebuildPattern();
    double* values = matrix_.valuePtr();
    std::fill(values, values + matrix_.nonZeros(), 0.0);
    for (std::size_t i = 0; i < cursor_; ++i)
        values[slots_[i]] += values_[i];
    for (int d = 0; d < size_; ++d)
        if (fixed_[d])
            values[diagonalSlots_[d]] = 1.0;
    assembling_ = false;
}

void SparseAssembler::addToDiagonal(const DofVector& shift) {
    double* values = matrix_.valuePtr();
    for (int d = 0; d < size_; ++d)
        if (!fixed_[d])
            values[diagonalSlots_[d]] += shift[d];
}

void SparseAssembler::rebuildPattern() {
    // Unique keys of this pass plus every diagonal entry, sorted column-major.
    std::vector<std::uint64_t> unique(keys_.begin(), keys_.begin() + static_cast<long>(cursor_));
    for (int d = 0; d < size_; ++d)
        unique.push_back(key(d, d));
    std::sort(unique.begin(), unique.end());
    unique.erase(std::unique(unique.begin(), unique.end()), unique.end());

    matrix_ = SparseMatrix(size_, size_);
    matrix_.resizeNonZeros(static_cast<long>(unique.size()));
    int* outer = matrix_.outerIndexPtr();
    int* inner = matrix_.innerIndexPtr();
    std::fill(outer, outer + size_ + 1, 0);
    for (std::size_t i = 0; i < unique.size(); ++i) {
        const int col = static_cast<int>(unique[i] >> 32);
        inner[i] = static_cast<int>(unique[i] & 0xffffffffu);
        ++outer[col + 1];
    }
    for (int c = 0; c < size_; ++c)
        outer[c + 1] += outer[c];

    const auto slotOf = [&](std::uint64_t k) {
        return static_cast<int>(std::lower_bound(unique.begin(), unique.end(), k) - unique.begin());
    };
    patternKeys_.assign(keys_.begin(), keys_.begin() + static_cast<long>(cursor_));
    slots_.resize(cursor_);
    for (std::size_t i = 0; i < cursor_; ++i)
        slots_[i] = slotOf(patternKeys_[i]);
    diagonalSlots_.resize(size_);
    for (int d = 0; d < size_; ++d)
        diagonalSlots_[d] = slotOf(key(d, d));

    patternValid_ = true;
    ++patternVersion_;
}

void SparseAssembler::multiply(const DofVector& x, DofVector& y) const {
    multiplySymmetricLower(matrix_, x, y);
}

void multiplySymmetricLower(const SparseMatrix& a, const DofVector& x, DofVector& y) {
    y.setZero(a.rows());
    const int* outer = a.outerIndexPtr();
    const int* inner = a.innerIndexPtr();
    const double* values = a.valuePtr();
    for (int col = 0; col < a.cols(); ++col) {
        double sum = 0;
        for (int k = outer[col]; k < outer[col + 1]; ++k) {
            const int row = inner[k];
            y[row] += values[k] * x[col];
            if (row != col)
                sum += values[k] * x[row]; // the mirrored upper entry (col, row)
        }
        y[col] += sum;
    }
}

} // namespace flexgraph
