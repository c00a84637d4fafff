#pragma once
/// A component that reports a result of the run in summary.json: a success
/// criterion (the paper's "ring seated around the cylinder"), a monitor's
/// peak values. Each reporter's object appears under "results", keyed by the
/// component's path; reporters that judge success also set the run's
/// top-level "success" (true only when every judging reporter says true).
///
/// A component opts in by deriving from ResultReporter as well as from its
/// component kind. Reports are made from the states' current values, after
/// the last step.

#include <optional>

#include <nlohmann/json.hpp>

namespace flexgraph {

class ResultReporter {
public:
    virtual ~ResultReporter() = default;
    /// The reporter's result as a JSON object (numbers in SI units).
    virtual nlohmann::ordered_json result() const = 0;
    /// Whether the run succeeded by this reporter's criterion; nullopt if it
    /// does not judge success.
    virtual std::optional<bool> success() const { return std::nullopt; }
};

} // namespace flexgraph
