#include "framework/linalg/SymmetricBlockProduct.h"

#include <algorithm>

#include "framework/core/WorkerPool.h"

namespace flexgraph {

namespace {

/// Blocks per part of a product (about 0.6 MB of values): enough work to
/// outweigh a hand-off to a thread. A matrix of fewer is one part.
constexpr int blocksPerPart = 8192;
/// At most this many parts: each costs a vector of y's size to add.
constexpr int maxParts = 8;
/// Block rows per part of the final sum over the parts.
constexpr int rowsPerSumPart = 4096;

} // namespace

void SymmetricBlockProduct::update(const SparseMatrix& lower, std::uint64_t patternVersion) {
    scalar_ = &lower;
    blocked_ = lower.rows() % 3 == 0 && lower.rows() == lower.cols();
    if (!blocked_)
        return;
    if (patternVersion != version_ || lower.rows() != 3 * blockCount_ ||
        static_cast<std::size_t>(lower.nonZeros()) != destination_.size()) {
        analyse(lower);
        version_ = patternVersion;
    }
    std::fill(values_.begin(), values_.end(), 0.0);
    const double* v = lower.valuePtr();
    for (std::size_t k = 0; k < destination_.size(); ++k) {
        values_[static_cast<std::size_t>(destination_[k])] = v[k];
        if (mirror_[k] >= 0)
            values_[static_cast<std::size_t>(mirror_[k])] = v[k];
    }
}

void SymmetricBlockProduct::analyse(const SparseMatrix& lower) {
    blockCount_ = static_cast<int>(lower.rows() / 3);
    const int* outer = lower.outerIndexPtr();
    const int* inner = lower.innerIndexPtr();
    // The block rows of each block column: its diagonal, then the rows of
    // its three scalar columns, sorted and unique.
    columnBegin_.assign(1, 0);
    blockRow_.clear();
    std::vector<int> rows;
    for (int J = 0; J < blockCount_; ++J) {
        rows.assign(1, J);
        for (int c = 3 * J; c < 3 * J + 3; ++c)
            for (int k = outer[c]; k < outer[c + 1]; ++k)
                if (inner[k] / 3 > J)
                    rows.push_back(inner[k] / 3);
        std::sort(rows.begin() + 1, rows.end());
        rows.erase(std::unique(rows.begin() + 1, rows.end()), rows.end());
        blockRow_.insert(blockRow_.end(), rows.begin(), rows.end());
        columnBegin_.push_back(static_cast<int>(blockRow_.size()));
    }
    values_.assign(9 * blockRow_.size(), 0.0);
    destination_.resize(static_cast<std::size_t>(lower.nonZeros()));
    mirror_.resize(destination_.size());
    for (int c = 0; c < static_cast<int>(lower.cols()); ++c) {
        const int J = c / 3;
        const auto first = blockRow_.begin() + columnBegin_[J], last = blockRow_.begin() + columnBegin_[J + 1];
        for (int k = outer[c]; k < outer[c + 1]; ++k) {
            const int r = inner[k], I = r / 3;
            // The diagonal block first, then the sorted block rows.
            const auto at = I == J ? first : std::lower_bound(first + 1, last, I);
            const int block = static_cast<int>(at - blockRow_.begin());
            destination_[static_cast<std::size_t>(k)] = 9 * block + (r % 3) + 3 * (c % 3);
            mirror_[static_cast<std::size_t>(k)] = I == J && r != c ? 9 * block + (c % 3) + 3 * (r % 3) : -1;
        }
    }
    // Parts of about equal block counts, from the pattern alone.
    const int blocks = static_cast<int>(blockRow_.size());
    const int parts = std::clamp((blocks + blocksPerPart - 1) / blocksPerPart, 1, maxParts);
    partBegin_.assign(1, 0);
    for (int p = 1, J = 0; p < parts; ++p) {
        while (J < blockCount_ && columnBegin_[J] < static_cast<long>(blocks) * p / parts)
            ++J;
        partBegin_.push_back(J);
    }
    partBegin_.push_back(blockCount_);
    partSums_.assign(parts > 1 ? static_cast<std::size_t>(parts) : 0, DofVector::Zero(3 * blockCount_));
}

void SymmetricBlockProduct::addColumns(int first, int last, const DofVector& x, DofVector& y) const {
    const double* values = values_.data();
    for (int J = first; J < last; ++J) {
        const Vec3 xJ = x.segment<3>(3 * J);
        const int begin = columnBegin_[J], end = columnBegin_[J + 1];
        // The diagonal block is stored whole: y_J += D x_J + sum B^T x_I.
        Vec3 yJ = Eigen::Map<const Mat3>(values + 9 * begin) * xJ;
        for (int b = begin + 1; b < end; ++b) {
            const Eigen::Map<const Mat3> B(values + 9 * b);
            const int I = blockRow_[static_cast<std::size_t>(b)];
            y.segment<3>(3 * I) += B * xJ;
            yJ += B.transpose() * x.segment<3>(3 * I);
        }
        y.segment<3>(3 * J) += yJ;
    }
}

void SymmetricBlockProduct::multiply(const DofVector& x, DofVector& y) const {
    if (!blocked_) {
        multiplySymmetricLower(*scalar_, x, y);
        return;
    }
    y.setZero(3 * blockCount_);
    const std::size_t parts = partBegin_.size() - 1;
    if (parts == 1) {
        addColumns(0, blockCount_, x, y);
        return;
    }
    // Part p writes rows >= its first column only (lower blocks).
    auto columns = [&](std::size_t p) {
        const int first = partBegin_[p];
        DofVector& sum = partSums_[p];
        sum.tail(3 * (blockCount_ - first)).setZero();
        addColumns(first, partBegin_[p + 1], x, sum);
    };
    WorkerPool::shared().run(parts, columns);
    // y = the parts' sums, each row in part order.
    auto rows = [&](std::size_t r) {
        const int first = static_cast<int>(r) * rowsPerSumPart;
        const int last = std::min(first + rowsPerSumPart, blockCount_);
        for (std::size_t p = 0; p < parts && partBegin_[p] < last; ++p) {
            const int from = std::max(first, partBegin_[p]);
            y.segment(3 * from, 3 * (last - from)) += partSums_[p].segment(3 * from, 3 * (last - from));
        }
    };
    WorkerPool::shared().run(static_cast<std::size_t>((blockCount_ + rowsPerSumPart - 1) / rowsPerSumPart), rows);
}

} // namespace flexgraph
