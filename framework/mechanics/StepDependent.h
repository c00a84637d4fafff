#pragma once
/// A force field whose energy depends on the step being solved, not only on
/// the configuration: lagged dissipative terms such as friction, written as a
/// potential of the step's displacement from the step start (IPC's friction
/// dissipation potential). The ODE solver calls beginStep with the step's
/// start q0 and length h before it minimises the step's objective, once per
/// (sub)step, and again after a rejected substep with the restored start.
/// Static solves do not call it.
///
/// A component opts in by deriving from StepDependent as well and registering
/// in compileInto, as for TimeDependent:
///
///     void compileInto(SystemBuilder& b) override {
///         ForceField::compileInto(b);
///         b.addStepDependent(*this);
///     }

#include <vector>

#include "framework/mechanics/Configuration.h"

namespace flexgraph {

class MechanicalState;

class StepDependent {
public:
    virtual ~StepDependent() = default;
    /// The step from q0 (the system's configuration) over h (s) begins.
    /// When stepStates() names mapped states, q0 is the extended
    /// configuration holding them too (MappedSpace.h).
    virtual void beginStep(const Configuration& q0, double h) = 0;
    /// The mapped states whose positions beginStep reads; none by default.
    virtual std::vector<const MechanicalState*> stepStates() const { return {}; }
};

} // namespace flexgraph
