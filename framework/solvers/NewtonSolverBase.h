#pragma once
/// What StaticSolver and EulerImplicitSolver share: the link to their linear
/// solver and Newton settings, and the Newton loop itself.

#include <memory>

#include "framework/core/Node.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/solvers/NewtonMinimizer.h"
#include "framework/solvers/NewtonRaphsonSolver.h"
#include "framework/solvers/OdeSolver.h"

namespace flexgraph {

class NewtonSolverBase : public OdeSolver {
public:
    Link<LinearSolver> l_linearSolver{this, "linearSolver",
                                      "linear solver for the Newton steps; default: the one in this "
                                      "node or the nearest ancestor",
                                      "LinearSolver"};
    Link<NewtonRaphsonSolver> l_newton{this, "newtonSolver",
                                       "Newton settings; default: a NewtonRaphsonSolver in this node or "
                                       "an ancestor, else built-in defaults",
                                       "NewtonRaphsonSolver"};

    void init(InitContext& ctx) override;
    void setup(MechanicalSystem& system) override;
    std::string factorizeStepMatrix(const Configuration& q) override;
    bool solveStepMatrix(const DofVector& f, DofVector& dx) override;

protected:
    /// The objective the last step minimised (its start and h kept).
    virtual Objective& stepObjective() = 0;
    /// Newton settings from the linked component, or the defaults; read once at init.
    virtual NewtonSettings newtonSettings() const;
    /// Runs Newton and emits the warnings the settings ask for; `value`, if
    /// given, is the objective at q (already evaluated by the caller).
    NewtonReport runNewton(Objective& objective, Configuration& q, const double* value = nullptr,
                           const DofVector* gradient = nullptr);
    /// runNewton from `guess` (constraints enforced by the caller) when the
    /// objective is finite there, swapping it into q, else from q. With
    /// factorisation reuse Newton starts without a Hessian, so the guess'
    /// gradient comes in the same pass as its value (into guessGradient);
    /// without, the first Hessian comes in that pass too.
    NewtonReport runNewtonFromGuess(Objective& objective, Configuration& q, Configuration& guess,
                                    DofVector& guessGradient);

    MechanicalSystem* system_ = nullptr;
    LinearSolver* linearSolver_ = nullptr;
    NewtonRaphsonSolver* newton_ = nullptr;
    std::unique_ptr<NewtonMinimizer> minimizer_;
    NewtonSettings settings_;
};

} // namespace flexgraph
