#include "framework/solvers/NewtonSolverBase.h"

#include <cmath>

#include "framework/core/Messages.h"
#include "framework/solvers/LinearSolverLookup.h"

namespace flexgraph {

void NewtonSolverBase::init(InitContext& ctx) {
    linearSolver_ = &resolveLinearSolver(ctx, *this, l_linearSolver);
    newton_ = l_newton.get();
    if (newton_ == nullptr)
        newton_ = findInContext<NewtonRaphsonSolver>(*node(), "NewtonRaphsonSolver");
    if (newton_ != nullptr)
        ctx.require(*newton_);
    settings_ = newtonSettings();
}

void NewtonSolverBase::setup(MechanicalSystem& system) {
    system_ = &system;
    minimizer_ = std::make_unique<NewtonMinimizer>(system, *linearSolver_);
}

std::string NewtonSolverBase::factorizeStepMatrix(const Configuration& q) {
    const LinearSolver::Status status = minimizer_->factorizeAt(stepObjective(), q);
    if (status == LinearSolver::Status::Ok)
        return {};
    return std::string("the step matrix could not be factorised by ") + linearSolver_->path() + ": " +
           toString(status) + (linearSolver_->lastMessage().empty() ? "" : " (" + linearSolver_->lastMessage() + ")");
}

bool NewtonSolverBase::solveStepMatrix(const DofVector& f, DofVector& dx) {
    const LinearSolver::Status status = minimizer_->solveWithFactor(f, dx);
    return status == LinearSolver::Status::Ok || status == LinearSolver::Status::NotConverged;
}

NewtonSettings NewtonSolverBase::newtonSettings() const {
    if (newton_ != nullptr)
        return newton_->settings();
    return NewtonRaphsonSolver().settings();
}

NewtonReport NewtonSolverBase::runNewton(Objective& objective, Configuration& q, const double* value,
                                         const DofVector* gradient) {
    NewtonReport r = minimizer_->minimize(objective, q, settings_, value, gradient);
    const bool warnLineSearch = newton_ == nullptr || newton_->d_warnWhenLineSearchFails.value();
    if (r.regularizedSteps > 0 && warnLineSearch && d_printLog.value())
        messages::emit({Severity::Warning, location(), path(),
                        "Newton needed " + std::to_string(r.regularizedSteps) +
                            " regularised retries (line search failed or matrix indefinite)"});
    return r;
}

NewtonReport NewtonSolverBase::runNewtonFromGuess(Objective& objective, Configuration& q, Configuration& guess,
                                                  DofVector& guessGradient) {
    if (settings_.reuseFactorization > 0) {
        // The first iteration may reuse the old factor: the guess's value
        // and gradient, without a Hessian.
        const double guessValue = objective.valueAndGradient(guess, guessGradient);
        const bool useGuess = std::isfinite(guessValue);
        if (useGuess)
            q.q.swap(guess.q);
        return runNewton(objective, q, useGuess ? &guessValue : nullptr, useGuess ? &guessGradient : nullptr);
    }
    // The guess's value, gradient and Hessian in one pass; from q itself
    // where the guess is invalid (an element inverted).
    q.q.swap(guess.q);
    NewtonReport r = runNewton(objective, q, nullptr, nullptr);
    if (!r.invalidStart)
        return r;
    q.q.swap(guess.q);
    return runNewton(objective, q, nullptr, nullptr);
}

} // namespace flexgraph
