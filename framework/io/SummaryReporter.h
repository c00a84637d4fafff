#pragma once
/// A component that adds named numbers to the run summary (summary.json,
/// "reports", keyed by the component's path), evaluated once when the run
/// has ended: e.g. a contact force field's number of active contacts.
/// A component opts in by deriving from SummaryReporter as well.

#include <string>
#include <utility>
#include <vector>

namespace flexgraph {

class SummaryReporter {
public:
    virtual ~SummaryReporter() = default;
    /// (name, value) pairs, in a fixed order; values are SI.
    virtual std::vector<std::pair<std::string, double>> summaryValues() const = 0;
};

} // namespace flexgraph
