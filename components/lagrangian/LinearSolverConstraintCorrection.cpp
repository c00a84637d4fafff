/// LinearSolverConstraintCorrection and GenericConstraintCorrection: the
/// exact compliance C = A^-1 of the system's step, A the Hessian of the ODE
/// solver's last step at the free configuration (M/h^2 + C_d/h + K for
/// backward Euler, N/m), factorised by the ODE solver's own linear solver.
/// W = H A^-1 H^T then couples every constraint on the body through its
/// stiffness, and the correction dq = A^-1 H^T lambda is the step's
/// linearised response to the constraint forces.

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/lagrangian/ConstraintCorrection.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/solvers/OdeSolver.h"

namespace flexgraph {

namespace {

class LinearSolverConstraintCorrection : public ConstraintCorrection {
public:
    Data<double> d_regularization{this, "regularizationTerm", 0.0, "added to W's diagonal on this body's rows (m/N)",
                                  rules::nonNegative<double>()};
    Data<double> d_complianceFactor{this, "complianceFactor", 1.0,
                                    "GenericConstraintCorrection's scale of the compliance (1: the exact one)",
                                    rules::positive<double>()};

    void prepare(MechanicalSystem& system, const Configuration& qFree, double) override {
        solver_ = system.solver;
        const std::string why = solver_->factorizeStepMatrix(qFree);
        if (!why.empty())
            throw SceneError(location(), path(),
                             "cannot solve with the step matrix of " + solver_->path() + ": " + why);
    }

    void addCompliance(const DofVector& f, DofVector& dq) override {
        if (!solver_->solveStepMatrix(f, solution_))
            throw SceneError(location(), path(), "the solve with the step matrix of " + solver_->path() + " failed");
        dq += d_complianceFactor.value() * solution_;
    }

    double regularization() const override { return d_regularization.value(); }

private:
    OdeSolver* solver_ = nullptr;
    DofVector solution_;
};

/// SOFA's LinearSolverConstraintCorrection names the linear solver; it must
/// be the one its ODE solver uses, whose factor of the step is reused.
class NamedLinearSolverConstraintCorrection final : public LinearSolverConstraintCorrection {
public:
    Link<LinearSolver> l_linearSolver{this, "linearSolver",
                                      "the ODE solver's linear solver (flexgraph solves with the ODE solver's own, "
                                      "which must be this one when it is set)",
                                      "LinearSolver"};

    void init(InitContext& ctx) override {
        if (LinearSolver* named = l_linearSolver.get()) {
            LinearSolver* own = nullptr;
            try {
                own = findInContext<LinearSolver>(*node(), "linear solver");
            } catch (const ComponentError&) { // several here: the link chose one
                own = named;
            }
            if (own != named)
                throw ComponentError("linearSolver " + named->path() +
                                     " is not the linear solver of this node's ODE solver; flexgraph's correction "
                                     "solves with the ODE solver's own");
            ctx.require(*named);
        }
    }
};

const bool registeredLinear = registerComponent<NamedLinearSolverConstraintCorrection>(
    {.tag = "LinearSolverConstraintCorrection",
     .description = "Lagrangian constraint correction with the exact compliance of the ODE solver's step matrix"});
const bool registeredGeneric = registerComponent<LinearSolverConstraintCorrection>(
    {.tag = "GenericConstraintCorrection",
     .description = "Lagrangian constraint correction with the exact compliance of the ODE solver's step matrix"});

} // namespace
} // namespace flexgraph
