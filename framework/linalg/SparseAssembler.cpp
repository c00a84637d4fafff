#include "framework/linalg/SparseAssembler.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace flexgraph {

void SparseAssembler::configure(const DofMap& map) {
    if (&map != map_ || map.structureVersion() != mapVersion_) {
        map_ = &map;
        mapVersion_ = map.structureVersion();
        size_ = map.size();
        patternValid_ = false;
    }
}

void SparseAssembler::configure(int size, const std::vector<std::uint8_t>& fixedDofs) {
    if (static_cast<int>(fixedDofs.size()) != size)
        throw std::logic_error("SparseAssembler: fixed-DOF mask has the wrong size");
    if (map_ != &ownMap_ || size != size_ || fixedDofs != fixed_) {
        fixed_ = fixedDofs;
        ownMap_.reset(size);
        for (int d = 0; d < size; ++d)
            if (fixedDofs[static_cast<std::size_t>(d)])
                ownMap_.fix(d);
        ownMap_.seal();
    }
    configure(ownMap_);
}

void SparseAssembler::begin() {
    cursor_ = 0;
    sourceAdds_.clear();
    matchesPattern_ = patternValid_;
    assembling_ = true;
}

namespace {

/// Pattern versions are unique over all assemblers, so that a solver or a
/// plan that remembers one cannot confuse two assemblers.
std::uint64_t nextPatternVersion() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

} // namespace

template <class Emit>
void SparseAssembler::forEachTarget(int row, int col, Emit&& emit) const {
    const DofMap::Role rr = map_->role(row), rc = map_->role(col);
    if (rr == DofMap::Role::Free && rc == DofMap::Role::Free) {
        if (row >= col) // the upper triangle is stored by symmetry
            emit(row, col, nullptr, nullptr);
        return;
    }
    if (rr == DofMap::Role::Fixed || rc == DofMap::Role::Fixed)
        return;
    // Both (row, col) and (col, row) arrive; each lands where it maps, and the
    // lower triangle of P^T H P keeps what falls on or below the diagonal.
    const DofMap::Term self[2] = {{row, 1.0}, {col, 1.0}};
    const bool rowSlave = rr == DofMap::Role::Slave;
    const bool colSlave = rc == DofMap::Role::Slave;
    const DofMap::Term* rb = rowSlave ? map_->termsBegin(row) : &self[0];
    const DofMap::Term* re = rowSlave ? map_->termsEnd(row) : &self[0] + 1;
    const DofMap::Term* cb = colSlave ? map_->termsBegin(col) : &self[1];
    const DofMap::Term* ce = colSlave ? map_->termsEnd(col) : &self[1] + 1;
    for (const DofMap::Term* r = rb; r != re; ++r) {
        if (!map_->isFree(r->master))
            continue;
        for (const DofMap::Term* c = cb; c != ce; ++c)
            if (map_->isFree(c->master) && r->master >= c->master)
                emit(r->master, c->master, rowSlave ? r : nullptr, colSlave ? c : nullptr);
    }
}

void SparseAssembler::add(int row, int col, double value) {
    forEachTarget(row, col, [&](int r, int c, const DofMap::Term* rowTerm, const DofMap::Term* colTerm) {
        if (rowTerm == nullptr && colTerm == nullptr) {
            record(r, c, value);
            return;
        }
        const double a = rowTerm != nullptr ? rowTerm->coefficient : 1.0;
        const double b = colTerm != nullptr ? colTerm->coefficient : 1.0;
        record(r, c, a * b * value);
    });
}

void SparseAssembler::addLowerTriangle(const SparseAssembler& source, double scale) {
    if (!assembling_ || source.assembling_ || !source.patternValid_ || source.size_ != size_ || &source == this)
        throw std::logic_error("SparseAssembler::addLowerTriangle: the source must be another finished assembler of "
                               "the same size, added between begin() and finish()");
    sourceAdds_.push_back({&source, source.patternVersion_, scale});
}

template <class Visit>
void SparseAssembler::forEachSourceTarget(const SparseMatrix& lower, Visit&& visit) const {
    const int* outer = lower.outerIndexPtr();
    const int* inner = lower.innerIndexPtr();
    for (int col = 0; col < lower.cols(); ++col)
        for (int k = outer[col]; k < outer[col + 1]; ++k) {
            const int row = inner[k];
            const auto emit = [&](int r, int c, const DofMap::Term* rowTerm, const DofMap::Term* colTerm) {
                visit(k, r, c, rowTerm, colTerm);
            };
            forEachTarget(row, col, emit);
            if (row != col)
                forEachTarget(col, row, emit);
        }
}

bool SparseAssembler::sourcesMatchPattern() const {
    if (sourceAdds_.size() != patternSources_.size())
        return false;
    for (std::size_t j = 0; j < sourceAdds_.size(); ++j)
        if (sourceAdds_[j].source != patternSources_[j].source || sourceAdds_[j].version != patternSources_[j].version)
            return false;
    return true;
}

void SparseAssembler::addSources(double* values) const {
    for (std::size_t j = 0; j < sourceAdds_.size(); ++j) {
        const double scale = sourceAdds_[j].scale;
        const double* source = sourceAdds_[j].source->matrix_.valuePtr();
        for (std::size_t t = planBegin_[j]; t < planBegin_[j + 1]; ++t) {
            const PlanTerm& p = plan_[t];
            const double value = scale * source[p.sourceEntry];
            if (p.rowTerm < 0 && p.colTerm < 0) {
                values[p.slot] += value;
                continue;
            }
            // The coefficients as add() applies them: a b (scale A_ij).
            const double a = p.rowTerm >= 0 ? map_->coefficient(p.rowTerm) : 1.0;
            const double b = p.colTerm >= 0 ? map_->coefficient(p.colTerm) : 1.0;
            values[p.slot] += a * b * value;
        }
    }
}

void SparseAssembler::recordNew(std::size_t i, std::uint64_t k, double value) {
    if (matchesPattern_) {
        // The first key that differs from the pattern: the keys before it
        // are the pattern's, which the replay did not store.
        matchesPattern_ = false;
        firstNew_ = i;
        keys_.assign(patternKeys_.begin(), patternKeys_.begin() + static_cast<long>(i));
    }
    if (keys_.size() <= i)
        keys_.resize(i + 1);
    if (values_.size() <= i)
        values_.resize(i + 1);
    keys_[i] = k;
    values_[i] = value;
}

void SparseAssembler::addBlock(int row, int col, const Mat3& block) {
    const auto free3 = [&](int first) {
        return map_->isFree(first) && map_->isFree(first + 1) && map_->isFree(first + 2);
    };
    if (!free3(row) || !free3(col)) {
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                add(row + r, col + c, block(r, c));
        return;
    }
    // The common case, all nine entries free: the same keys in the same
    // order as add() would record, without its per-entry role checks.
    if (row + 2 < col)
        return; // strictly above the diagonal: stored by symmetry
    if (row >= col + 3) {
        // While the pass replays the pattern, the nine keys are checked at
        // once and the values stored without record()'s per-entry branches.
        const std::size_t i = cursor_;
        if (matchesPattern_ && i + 9 <= patternKeys_.size()) {
            const std::uint64_t* expected = patternKeys_.data() + i;
            bool same = true;
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r)
                    same &= expected[3 * c + r] == key(row + r, col + c);
            if (same) {
                double* v = values_.data() + i; // values_ holds at least the pattern's length
                for (int c = 0; c < 3; ++c)
                    for (int r = 0; r < 3; ++r)
                        v[3 * c + r] = block(r, c);
                cursor_ = i + 9;
                return;
            }
        }
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                record(row + r, col + c, block(r, c));
        return;
    }
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (row + r >= col + c)
                record(row + r, col + c, block(r, c));
}

void SparseAssembler::finish() {
    const bool sequenceMatches = matchesPattern_ && cursor_ == patternKeys_.size();
    const bool sourcesMatch = sourcesMatchPattern();
    if (!sequenceMatches || !sourcesMatch) {
        // A pass that matched so far (shorter, or with other sources): its
        // keys are the pattern's prefix, which the replay did not store.
        if (matchesPattern_) {
            keys_.assign(patternKeys_.begin(), patternKeys_.begin() + static_cast<long>(cursor_));
            firstNew_ = cursor_;
        }
        matchesPattern_ = false;
        const PatternFit fit = sourcesMatch && patternValid_ ? fitIntoPattern() : PatternFit::Fresh;
        if (fit != PatternFit::Reused)
            rebuildPattern(fit == PatternFit::Grow);
    }
    double* values = matrix_.valuePtr();
    std::fill(values, values + matrix_.nonZeros(), 0.0);
    addSources(values);
    for (std::size_t i = 0; i < cursor_; ++i)
        values[slots_[i]] += values_[i];
    for (int d = 0; d < size_; ++d)
        if (!map_->isFree(d))
            values[diagonalSlots_[d]] = 1.0;
    assembling_ = false;
}

void SparseAssembler::addToDiagonal(const DofVector& shift) {
    double* values = matrix_.valuePtr();
    for (int d = 0; d < size_; ++d)
        if (map_->isFree(d))
            values[diagonalSlots_[d]] += shift[d];
}

SparseAssembler::PatternFit SparseAssembler::fitIntoPattern() {
    // A pattern far larger than this pass's keys is rebuilt afresh, so that
    // contact pairs long gone do not accumulate.
    if (matrix_.nonZeros() > 2 * static_cast<long>(cursor_) + size_)
        return PatternFit::Fresh;
    const int* outer = matrix_.outerIndexPtr();
    const int* inner = matrix_.innerIndexPtr();
    slots_.resize(cursor_);
    for (std::size_t i = firstNew_; i < cursor_; ++i) {
        const int col = static_cast<int>(keys_[i] >> 32), row = static_cast<int>(keys_[i] & 0xffffffffu);
        const int* begin = inner + outer[col];
        const int* end = inner + outer[col + 1];
        const int* at = std::lower_bound(begin, end, row);
        if (at == end || *at != row)
            return PatternFit::Grow;
        slots_[i] = static_cast<int>(at - inner);
    }
    patternKeys_.assign(keys_.begin(), keys_.begin() + static_cast<long>(cursor_));
    return PatternFit::Reused;
}

void SparseAssembler::rebuildPattern(bool keepPattern) {
    // Unique keys of this pass, of its sources and every diagonal entry
    // (and, when growing, of the present pattern), sorted column-major.
    std::vector<std::uint64_t> unique(keys_.begin(), keys_.begin() + static_cast<long>(cursor_));
    if (keepPattern)
        for (int c = 0; c < size_; ++c)
            for (int j = matrix_.outerIndexPtr()[c]; j < matrix_.outerIndexPtr()[c + 1]; ++j)
                unique.push_back(key(matrix_.innerIndexPtr()[j], c));
    for (int d = 0; d < size_; ++d)
        unique.push_back(key(d, d));
    for (const SourceAdd& s : sourceAdds_)
        forEachSourceTarget(s.source->matrix_, [&](int, int r, int c, const DofMap::Term*, const DofMap::Term*) {
            unique.push_back(key(r, c));
        });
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

    plan_.clear();
    planBegin_.assign(1, 0);
    const auto termIndex = [&](const DofMap::Term* t) {
        return t != nullptr ? map_->termIndex(t) : -1;
    };
    for (const SourceAdd& s : sourceAdds_) {
        forEachSourceTarget(s.source->matrix_,
                            [&](int k, int r, int c, const DofMap::Term* rowTerm, const DofMap::Term* colTerm) {
                                plan_.push_back({k, slotOf(key(r, c)), termIndex(rowTerm), termIndex(colTerm)});
                            });
        planBegin_.push_back(plan_.size());
    }
    patternSources_ = sourceAdds_;

    patternValid_ = true;
    patternVersion_ = nextPatternVersion();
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
        // Rows ascend in a column of the lower triangle: the diagonal, if
        // stored, comes first, and the loop below it needs no test.
        int k = outer[col];
        const int end = outer[col + 1];
        const double xc = x[col];
        if (k < end && inner[k] == col) {
            y[col] += values[k] * xc;
            ++k;
        }
        double sum = 0;
        for (; k < end; ++k) {
            const int row = inner[k];
            y[row] += values[k] * xc;
            sum += values[k] * x[row]; // the mirrored upper entry (col, row)
        }
        y[col] += sum;
    }
}

} // namespace flexgraph
