#pragma once
/// SOFA's pulseMode pressure as a function of time (Pa): from 0 it moves at
/// `speed` (Pa/s) to `first` (SOFA's `pressure`), then back and forth
/// between `first` and `other` (`pressureLowerBound`) at the same speed, a
/// triangle wave. SOFA steps the same ramp by speed * dt at each force
/// evaluation, from 0, and clamps at the bounds; the two agree at every step
/// time when the bounds are whole steps apart, and otherwise differ where
/// SOFA's clamping shifts its later steps. A function of t has, at each t,
/// the potential -p(t) V, which SOFA's stepped state has not.

#include <algorithm>
#include <cmath>

namespace flexgraph {

struct PressurePulse {
    double first = 0; ///< first bound reached (Pa)
    double other = 0; ///< the opposite bound (Pa)
    double speed = 0; ///< rate of change (Pa/s), > 0

    double at(double t) const {
        const double rise = std::abs(first) / speed; // time to reach `first` from 0
        if (t <= rise)
            return std::copysign(speed * std::max(t, 0.0), first);
        const double half = std::abs(first - other) / speed;
        const double phase = std::fmod(t - rise, 2 * half);
        const double towardOther = other > first ? 1.0 : -1.0;
        return phase <= half ? first + towardOther * speed * phase : other - towardOther * speed * (phase - half);
    }
};

} // namespace flexgraph
