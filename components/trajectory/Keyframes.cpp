#include "components/trajectory/Keyframes.h"

#include <cmath>

#include "framework/core/Text.h"

namespace flexgraph {

const char* kindName(StateKind kind) {
    return stateTemplateName(kind);
}

std::string keyframeProblem(const Keyframes& k) {
    if (k.times.empty())
        return "no keyframes: give at least one time and pose";
    if (k.poses.size() != k.times.size())
        return std::to_string(k.times.size()) + " times but " + std::to_string(k.poses.size()) +
               " positions; give one position per time";
    for (std::size_t i = 0; i < k.times.size(); ++i) {
        if (!std::isfinite(k.times[i]))
            return "time " + std::to_string(i) + " is not finite";
        if (i > 0 && !(k.times[i] > k.times[i - 1]))
            return "times must increase: keyframe " + std::to_string(i) + " at t = " + text::formatDouble(k.times[i]) +
                   " s follows t = " + text::formatDouble(k.times[i - 1]) + " s";
        const Rigid3& p = k.poses[i];
        if (!p.center.allFinite() || !p.orientation.coeffs().allFinite())
            return "pose " + std::to_string(i) + " is not finite";
        if (std::abs(p.orientation.norm() - 1.0) > 1e-3)
            return "orientation " + std::to_string(i) + " is not a unit quaternion (norm " +
                   text::formatDouble(p.orientation.norm()) + ")";
    }
    return {};
}

} // namespace flexgraph
