#pragma once
/// A constraint of SOFA's Lagrangian route (ConstraintProblem.h), solved by
/// FreeMotionAnimationLoop after the free motion: attachments
/// (BilateralLagrangianConstraint), contacts (the FrictionContactConstraint
/// response of a CollisionPipeline).

#include <vector>

#include "framework/lagrangian/ConstraintProblem.h"

namespace flexgraph {

class Component;
class MechanicalState;

class LagrangianConstraint {
public:
    virtual ~LagrangianConstraint() = default;

    /// The step begins from the states' current (published) positions:
    /// contacts are detected, and frozen normals taken, here.
    virtual void beginConstraintStep() {}
    /// Adds this constraint's blocks, their Jacobian rows and their
    /// violations at the states' free positions (published by the free motion).
    virtual void buildConstraints(ConstraintProblem& problem) = 0;
    /// Warm start: writes the last step's multipliers into problem.lambda()
    /// for the blocks that persist (the same contact, the same attachment).
    virtual void startFrom(ConstraintProblem& problem) const { (void)problem; }
    /// Keeps this step's solved multipliers for the next step's start.
    virtual void keepMultipliers(const ConstraintProblem& problem) { (void)problem; }
    /// The component, for messages.
    virtual const Component& owner() const = 0;
};

} // namespace flexgraph
