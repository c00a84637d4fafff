#pragma once
/// A controller (monitor, logger) that adds its results to the run summary:
/// summary.json gets an "outputs" object with one entry per such controller,
/// keyed by its path, in scene order. A controller opts in by deriving from
/// SummarySource as well as from Controller.

#include <string>

namespace flexgraph {

class SummarySource {
public:
    virtual ~SummarySource() = default;
    /// The results as the text of one JSON object. Print numbers with
    /// text::appendDouble so that they are exact and deterministic.
    virtual std::string summaryJson() const = 0;
};

} // namespace flexgraph
