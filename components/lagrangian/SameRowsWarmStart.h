#pragma once
/// Warm start for a constraint whose rows are the same every step (an
/// attachment, fixed points): its rows' multipliers, kept from the last
/// step, start the next solve when the row count is unchanged.

#include <vector>

#include "framework/lagrangian/ConstraintProblem.h"

namespace flexgraph {

class SameRowsWarmStart {
public:
    /// Brackets the constraint's blocks: call before it adds them, and after.
    void begin(const ConstraintProblem& problem) { first_ = problem.rowCount(), count_ = 0; }
    void end(const ConstraintProblem& problem) { count_ = problem.rowCount() - first_; }

    void startFrom(ConstraintProblem& problem) const {
        if (count_ != static_cast<int>(kept_.size()))
            return;
        for (int i = 0; i < count_; ++i)
            problem.lambda()[first_ + i] = kept_[static_cast<std::size_t>(i)];
    }
    void keep(const ConstraintProblem& problem) {
        kept_.resize(static_cast<std::size_t>(count_));
        for (int i = 0; i < count_; ++i)
            kept_[static_cast<std::size_t>(i)] = problem.lambda()[first_ + i];
    }

private:
    int first_ = 0, count_ = 0;
    std::vector<double> kept_;
};

} // namespace flexgraph
