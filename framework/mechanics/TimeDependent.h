#pragma once
/// A part of the model that changes with time: a force field following a
/// reference trajectory (HandController), a constraint switched on and off
/// (GraspConstraint). The ODE solver sets the time the configuration is
/// solved for before each (sub)step: t + h for backward Euler and statics.
///
/// A component opts in by deriving from TimeDependent as well as from its
/// component kind, and registering in compileInto:
///
///     void compileInto(SystemBuilder& b) override {
///         ForceField::compileInto(b);
///         b.addTimeDependent(*this);
///     }

namespace flexgraph {

class TimeDependent {
public:
    virtual ~TimeDependent() = default;
    /// The model at time t (s). Called with non-decreasing times within a
    /// step, and possibly again with the same time after a rejected substep.
    virtual void setTime(double t) = 0;
};

} // namespace flexgraph
