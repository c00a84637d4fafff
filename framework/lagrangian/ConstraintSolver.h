#pragma once
/// A constraint solver finds the multipliers lambda of one step's
/// ConstraintProblem: delta = delta_free + W lambda under each block's law.

#include "framework/core/Component.h"
#include "framework/lagrangian/ConstraintProblem.h"

namespace flexgraph {

/// The form in which a solver takes the compliance (ConstraintProblem.h).
enum class ComplianceForm { dense, unbuilt };

struct ConstraintSolveReport {
    int iterations = 0;
    double error = 0; ///< the solver's last change measure (m)
    bool converged = false;
};

class ConstraintSolver : public Component {
public:
    /// Solves `problem` (its compliance and violations set, its lambda the
    /// start guess). Throws ComponentError on a block law it cannot solve.
    virtual ConstraintSolveReport solve(ConstraintProblem& problem) = 0;
    /// Whether the sweeps start from the last step's multipliers (where the
    /// constraints persist) instead of zero: fewer sweeps, the same solution
    /// to the tolerance.
    virtual bool warmStart() const { return true; }
    /// The form of the compliance for a step of `rows` rows: W (the
    /// default), or its columns per system for the solvers that need only
    /// W's diagonal blocks and W lambda (ConstraintProblem::unbuilt).
    virtual ComplianceForm complianceForm(int /*rows*/) const { return ComplianceForm::dense; }

    void compileInto(SystemBuilder& builder) override;
};

} // namespace flexgraph
