#pragma once
/// The globalisation that flexgraph's three descent methods share:
/// NewtonMinimizer (every static and implicit solve), the
/// TrajectoryOptimizer's structured Newton solver and the ChompPlanner.
///
///  - Backtracking: trial step lengths alpha, alpha shrink, ... until one is
///    accepted, with Armijo's sufficient-decrease test E(alpha) <= E + c alpha
///    g.dx (g.dx < 0, the slope along the step).
///  - Round-off: an energy summed over thousands of terms is exact to a few
///    ulp per term; a change below 64 ulp of |E| is not measurable. Near a
///    minimum a step's decrease drowns in it, so a method that cannot see a
///    decrease there is converged (or accepts on a falling residual instead).
///  - The Levenberg-Marquardt schedule of the shift mu added to H when a step
///    fails: none at first, then 1e-8, raised tenfold per rejection and
///    lowered tenfold (to none below 1e-7) after each accepted step.
///
/// Each method keeps its own policy on top (what a trial is, what else it
/// must satisfy, what a failed search means); the numbers live here, once.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace flexgraph::linesearch {

/// The relative round-off of a double that is a sum of many terms: 64 ulp.
/// A change smaller than this times the value's magnitude is noise.
inline constexpr double relativeRoundoff = 64 * std::numeric_limits<double>::epsilon();

/// The round-off of an energy `value` (J): relative, but absolute below 1 J,
/// so that an energy near 0 does not make every change significant.
inline double energyRoundoff(double value) {
    return relativeRoundoff * std::max(1.0, std::abs(value));
}

/// Whether `change` (a predicted decrease, >= 0) is below the round-off of
/// `value` relative to |value| alone: unit-free, and strict when terms cancel.
inline bool negligibleAgainst(double change, double value) {
    return change <= relativeRoundoff * std::abs(value);
}

/// Whether a trial's energy differs from `value` by no more than round-off:
/// then Armijo's test cannot tell, and a method decides on its residual.
inline bool changeWithinRoundoff(double trialValue, double value) {
    return std::abs(trialValue - value) <= energyRoundoff(value);
}

/// Armijo's condition at step length alpha along a step of slope g.dx < 0.
inline bool sufficientDecrease(double trialValue, double value, double alpha, double slope, double coefficient) {
    return trialValue <= value + coefficient * alpha * slope;
}

/// The sufficient-decrease factor all three methods use.
inline constexpr double armijoCoefficient = 1e-4;

/// Which step lengths a backtracking search tries.
struct Backtracking {
    double initial = 1.0; ///< the first trial's step length
    double shrink = 0.5;  ///< the factor between trials
    double smallest = 0;  ///< no trial shorter than this
    int maxTrials = std::numeric_limits<int>::max();
};

/// Tries alpha = initial, initial shrink, initial shrink^2, ... (at most
/// maxTrials of them, none below smallest) until accept(alpha) holds.
/// Returns that alpha, or nothing when no trial was accepted.
template <class Accept>
std::optional<double> backtrack(const Backtracking& trials, Accept&& accept) {
    double alpha = trials.initial;
    for (int k = 0; k < trials.maxTrials && alpha >= trials.smallest; ++k, alpha *= trials.shrink)
        if (accept(alpha))
            return alpha;
    return std::nullopt;
}

/// The Levenberg-Marquardt shift schedule (dimensionless, relative to H's diagonal).
struct ShiftSchedule {
    static constexpr double first = 1e-8; ///< the first shift after a rejected step
    static constexpr double growth = 10;  ///< per rejection, and (inverse) per accepted step

    /// The next shift after a rejected step.
    static double raised(double mu) { return mu == 0 ? first : mu * growth; }
    /// The shift after an accepted step: a tenth, or none once below ten times the first.
    static double lowered(double mu) { return mu < 1e-7 ? 0 : mu * 0.1; }
};

} // namespace flexgraph::linesearch
