#pragma once
/// How many steps `flexgraph run` makes. A scene may state its own length, as
/// SOFA scenes do with the root's endTime: <Node name="root" dt="0.01"
/// endTime="4.5"> runs 450 steps. --steps on the command line wins; with
/// neither, one step is run and the caller says so.

#include <optional>
#include <string>

#include "framework/core/Node.h"

namespace flexgraph {

/// The most steps endTime / dt may ask for (about 1.5 years at 50 ms a step).
inline constexpr long maxRunSteps = 1'000'000'000L;
/// How close endTime / dt must be to a whole number, relative to it.
inline constexpr double stepCountTolerance = 1e-9;

struct RunLength {
    enum class Source { CommandLine, EndTime, Default };
    long steps = 1;
    Source source = Source::Default;
};

/// `requestedSteps` when given, else round(endTime / dt) from `root`, else one
/// step (Source::Default). Throws SceneError at the root node when endTime is
/// not a whole number of steps (within stepCountTolerance) or asks for more
/// than maxRunSteps.
RunLength runLength(const Node& root, std::optional<long> requestedSteps);

/// The advice printed when a run falls back to one step.
std::string defaultRunLengthAdvice(const Node& root);

} // namespace flexgraph
