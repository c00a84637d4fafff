#pragma once
/// A part of the model that bounds how far a solver may step: continuous
/// collision detection (components/collision), which keeps a Newton step or
/// a solver's start guess from carrying a surface through another between
/// two configurations whose energies are both finite (tunnelling).
///
/// Solvers ask MechanicalSystem::safeStepLength before they try a step; the
/// system gives each limiter the positions at both ends of the step (the
/// extended configurations, with the mapped states it reads, see
/// MappedSpace.h) and shortens the step to the smallest safe fraction. A
/// limiter assumes straight motion between the two ends: exact for points
/// of Vec3 states and linear mappings, an approximation through nonlinear
/// mappings (rigid frames), whose points move on arcs.
///
/// A component opts in by deriving from StepLimiter as well and registering
/// in compileInto (SystemBuilder::addStepLimiter).

#include <vector>

#include "framework/mechanics/Configuration.h"

namespace flexgraph {

class MechanicalState;

class StepLimiter {
public:
    virtual ~StepLimiter() = default;
    /// The states whose positions safeFraction reads (independent or mapped).
    virtual std::vector<const MechanicalState*> limitedStates() const = 0;
    /// The largest t in [0, 1] such that moving every point straight from
    /// its position in x0 to t of the way to its position in x1 is safe.
    virtual double safeFraction(const Configuration& x0, const Configuration& x1) const = 0;
};

} // namespace flexgraph
