#include "framework/simulation/RunLength.h"

#include <cmath>

#include "framework/core/Text.h"

namespace flexgraph {

RunLength runLength(const Node& root, std::optional<long> requestedSteps) {
    if (requestedSteps)
        return {*requestedSteps, RunLength::Source::CommandLine};
    if (!root.d_endTime.isSet())
        return {1, RunLength::Source::Default};
    const double endTime = root.d_endTime.value(), dt = root.dt();
    const double ratio = endTime / dt;
    const std::string stated = "endTime " + text::formatDouble(endTime) + " s with dt " + text::formatDouble(dt) +
                               " s is " + text::formatDouble(ratio) + " steps";
    if (!(ratio <= static_cast<double>(maxRunSteps)))
        throw SceneError(root.location(), root.path(),
                         stated + ", more than " + std::to_string(maxRunSteps) + "; shorten the run");
    const double whole = std::round(ratio);
    if (whole < 1 || std::abs(ratio - whole) > stepCountTolerance * whole)
        throw SceneError(root.location(), root.path(),
                         stated + ", not a whole number of steps: make endTime a multiple of dt (e.g. " +
                             text::formatDouble(std::max(1.0, whole) * dt) + ")");
    return {static_cast<long>(whole), RunLength::Source::EndTime};
}

std::string defaultRunLengthAdvice(const Node& root) {
    return "running 1 step (to t = " + text::formatDouble(root.dt()) +
           " s): the root node sets no endTime and no --steps was given; set endTime=\"T\" (s) on the root "
           "<Node> or pass --steps N";
}

} // namespace flexgraph
