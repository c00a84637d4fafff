#pragma once
/// An ODE solver advances the mechanical system of its node's subtree by one
/// step: StaticSolver (equilibrium) or EulerImplicitSolver (backward Euler).

#include <string>

#include "framework/core/Component.h"
#include "framework/mechanics/MechanicalSystem.h"

namespace flexgraph {

/// What one step cost and how it ended.
struct StepReport {
    bool converged = true;
    int newtonIterations = 0;
    int linearSolves = 0;
    int subSteps = 1;       ///< > 1 when the step was split to converge
    int loadIncrements = 0; ///< > 0 when the static solver stepped the load
    double residual = 0;    ///< final residual norm
    std::string failure;    ///< why it did not converge, naming the dominant component
};

class OdeSolver : public Component {
public:
    /// Called once after compilation, with the system this solver advances.
    virtual void setup(MechanicalSystem& system) = 0;
    /// Advances the system from time t by dt. The states' Data are up to date on return.
    virtual StepReport solve(double t, double dt) = 0;

    /// For LinearSolverConstraintCorrection: factorises the Hessian at q of
    /// the last step's objective (for backward Euler A = M/h^2 + C/h + K(q),
    /// N/m), so that solveStepMatrix solves A dx = f. Returns "" on
    /// success, else why not (a scheme without one, a matrix that is not
    /// positive definite).
    virtual std::string factorizeStepMatrix(const Configuration& q);
    /// dx = A^-1 f with that factor; f and dx zero on the fixed DOFs.
    virtual bool solveStepMatrix(const DofVector& f, DofVector& dx);
};

} // namespace flexgraph
