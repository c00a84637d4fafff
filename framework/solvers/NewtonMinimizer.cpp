#include "framework/solvers/NewtonMinimizer.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "framework/core/Text.h"

namespace flexgraph {

const char* toString(LinearSolver::Status s) {
    switch (s) {
    case LinearSolver::Status::Ok:
        return "ok";
    case LinearSolver::Status::NotPositiveDefinite:
        return "matrix not positive definite";
    case LinearSolver::Status::Singular:
        return "matrix singular";
    case LinearSolver::Status::NotConverged:
        return "iterative solve did not converge";
    }
    return "unknown";
}

double NewtonMinimizer::freeNorm(const DofVector& v) const {
    const auto& fixed = system_.fixedDofs();
    double s = 0;
    for (int i = 0; i < v.size(); ++i)
        if (!fixed[i])
            s += v[i] * v[i];
    return std::sqrt(s);
}

bool NewtonMinimizer::atRoundoff(const DofVector& dx, const Configuration& q) const {
    double scale = 1.0;
    for (double c : q.q)
        scale = std::max(scale, std::abs(c));
    return dx.lpNorm<Eigen::Infinity>() <= linesearch::relativeRoundoff * scale;
}

void NewtonMinimizer::prepare(Configuration& q, const NewtonSettings& settings) {
    hessian_.configure(system_.dofMap());
    gradient_.resize(system_.dofCount());
    system_.enforceConstraints(q);
    residualHistory_.clear();
    // Room for every iteration at once: a later solve that takes more
    // iterations than the earlier ones must not grow it inside a step.
    residualHistory_.reserve(static_cast<std::size_t>(settings.maxIterations) + 1);
    if (settings.restoreOnFailure)
        start_.q = q.q;
    sawInvalidTrial_ = false;
}

NewtonReport NewtonMinimizer::fail(NewtonReport& report, Objective& objective, Configuration& q,
                                   const NewtonSettings& settings, const std::string& why) {
    report.failure = failureReport(objective, q, why);
    if (sawInvalidTrial_)
        if (const std::string invalid = system_.explainInvalidEnergy(invalidTrial_); !invalid.empty())
            report.failure += "; the line search backed off from configurations the model rejects: " + invalid;
    if (settings.restoreOnFailure)
        q.q = start_.q;
    return report;
}

NewtonReport NewtonMinimizer::succeed(NewtonReport& report, const Configuration& q) {
    report.converged = true;
    system_.recordReactions(q, fullGradient_);
    return report;
}

LinearSolver::Status NewtonMinimizer::factorizeAt(Objective& objective, const Configuration& q) {
    hessian_.configure(system_.dofMap());
    system_.linearizeConstraints(q); // the assembler maps slave entries with it
    hessian_.begin();
    objective.hessian(q, hessian_);
    hessianAssembled_ = false;
    if (fullGradient_.size() == system_.dofCount())
        system_.addMapStiffness(q, fullGradient_, hessian_);
    hessian_.finish();
    const LinearSolver::Status status = linearSolver_.factorize(hessian_.matrix(), hessian_.patternVersion());
    factorCount_ = linearSolver_.factorizationCount();
    factorMapVersion_ = system_.dofMap().structureVersion();
    factorSize_ = system_.dofCount();
    factorUnregularized_ = status == LinearSolver::Status::Ok;
    return status;
}

LinearSolver::Status NewtonMinimizer::solveWithFactor(const DofVector& b, DofVector& x) {
    x.setZero(b.size());
    return linearSolver_.solve(b, x);
}

NewtonReport NewtonMinimizer::minimize(Objective& objective, Configuration& q, const NewtonSettings& settings,
                                       const double* startValue, const DofVector* startGradient) {
    NewtonReport report;
    prepare(q, settings);
    reuseRatio_ = settings.reuseFactorization;
    decrementTolerance_ = settings.decrementTolerance;
    correctionTolerance_ = settings.correctionTolerance;
    const bool reuse = reuseRatio_ > 0 && factorReusable();
    double value = 0, residual = 0;
    if (startValue == nullptr && !reuse) {
        // The value, gradient and first Hessian in one pass.
        value = startWithHessian(objective, q);
        if (std::isfinite(value))
            residual = reducedStartGradient(q);
    } else {
        value = startValue != nullptr ? *startValue : objective.value(q);
        if (std::isfinite(value))
            residual = this->startGradient(objective, q, reuse, startValue != nullptr ? startGradient : nullptr);
    }
    if (!std::isfinite(value)) {
        hessianAssembled_ = false;
        report.invalidStart = true;
        const std::string why = system_.explainInvalidEnergy(q);
        return fail(report, objective, q, settings,
                    "the starting configuration is invalid (infinite energy)" + (why.empty() ? why : ": " + why));
    }
    report.initialResidual = report.finalResidual = residual;
    residualHistory_.push_back(residual);
    if (residual <= settings.absoluteResidual) {
        if (hessianAssembled_)
            hessian_.finish();
        hessianAssembled_ = false;
        return succeed(report, q);
    }
    return iterate(objective, q, value, residual, reuse, settings, report);
}

NewtonReport NewtonMinimizer::iterate(Objective& objective, Configuration& q, double value, double residual, bool reuse,
                                      const NewtonSettings& settings, NewtonReport& report) {
    travelled_.setZero(system_.dofCount());
    lastStepFullNewton_ = lastStepChord_ = false;
    decrement_ = -1;
    // A previous solve's factor (the last time step's): a first chord step
    // is tried with it, and kept if it decreases the energy enough.
    stepDecrement_ = std::numeric_limits<double>::infinity();
    double mu = 0;
    bool chord = reuse && solveChord(); // this iteration may reuse the last factorisation
    while (report.iterations < settings.maxIterations) {
        ++report.iterations;
        sawInvalidTrial_ = false;
        StepResult result = chord ? chordStep(objective, q, value, settings) : StepResult::Rejected;
        if (result == StepResult::Accepted)
            ++report.chordSteps;
        else if (result != StepResult::AtRoundoff)
            result = regularizedStep(objective, q, value, mu, settings, report);
        if (result == StepResult::AtRoundoff)
            return succeed(report, q);
        if (result != StepResult::Accepted)
            return fail(report, objective, q, settings, "no step reduces the energy, even regularised");
        mu = linesearch::ShiftSchedule::lowered(mu);

        const double previous = residual;
        residual = acceptedGradient(q); // the line search evaluated it with the value
        report.finalResidual = residual;
        residualHistory_.push_back(residual);

        if (converged(residual, previous, settings, report) || decrementBelowRoundoff(value))
            return succeed(report, q);
        if (settings.failOnResidualGrowth && residual > previous)
            return fail(report, objective, q, settings,
                        "the residual grew from " + text::formatDouble(previous) + " to " +
                            text::formatDouble(residual));
        // The old factor is still a good model of H when the last iteration
        // shrank the decrement by rho (quadratic or fast linear convergence).
        chord = settings.reuseFactorization > 0 && decrement_ >= 0 &&
                decrement_ <= settings.reuseFactorization * stepDecrement_;
    }
    if (settings.acceptAtIterationLimit) {
        report.acceptedAtLimit = true;
        return succeed(report, q);
    }
    return fail(report, objective, q, settings,
                "not converged in " + std::to_string(settings.maxIterations) + " iterations");
}

double NewtonMinimizer::startGradient(Objective& objective, const Configuration& q, bool reuse,
                                      const DofVector* given) {
    if (reuse) {
        // The first iteration will try the old factor: H only if it fails.
        if (given != nullptr)
            fullGradient_ = *given;
        else
            objective.gradient(q, fullGradient_);
        hessianAssembled_ = false;
    } else {
        // The gradient and, since a solve rarely ends at its start, the
        // Hessian for the first iteration, in one pass.
        system_.linearizeConstraints(q); // the assembler maps slave entries with it
        hessian_.begin();
        objective.gradientAndHessian(q, fullGradient_, hessian_);
        hessianAssembled_ = true;
    }
    return reducedStartGradient(q);
}

double NewtonMinimizer::startWithHessian(Objective& objective, const Configuration& q) {
    system_.linearizeConstraints(q); // the assembler maps slave entries with it
    hessian_.begin();
    hessianAssembled_ = true;
    return objective.valueGradientAndHessian(q, fullGradient_, hessian_);
}

double NewtonMinimizer::reducedStartGradient(const Configuration& q) {
    gradient_ = fullGradient_;
    system_.reduce(q, gradient_);
    return freeNorm(gradient_);
}

bool NewtonMinimizer::factorReusable() const {
    // The linear solver holds our last factor, unregularised, of a system
    // with the same unknowns.
    return factorUnregularized_ && linearSolver_.factorizationCount() == factorCount_ &&
           system_.dofMap().structureVersion() == factorMapVersion_ && system_.dofCount() == factorSize_;
}

bool NewtonMinimizer::solveChord() {
    decrement_ = -1;
    rhs_ = -gradient_;
    chordStep_.setZero(rhs_.size());
    if (linearSolver_.solve(rhs_, chordStep_) != LinearSolver::Status::Ok)
        return false;
    const double decrement = -gradient_.dot(chordStep_);
    decrement_ = std::isfinite(decrement) ? decrement : -1;
    return decrement_ >= 0;
}

bool NewtonMinimizer::decrementBelowRoundoff(double value) {
    // Only a full, unregularised step says the factor is of H near q; after
    // a chord step, only if it shrank the decrement by rho (below).
    decrement_ = -1;
    if (!lastStepFullNewton_ && !lastStepChord_)
        return false;
    solveChord();
    if (lastStepChord_ && !(decrement_ <= reuseRatio_ * stepDecrement_))
        return false;
    // The Newton decrement -g.dx with the factor of the last step's H: when
    // even it is below the energy's round-off, another iteration (assembly
    // and factorisation) could not change q measurably.
    // Relative to |E| alone: a unit-free test, strict when terms cancel.
    // That factor may be of an indefinite H (the step was a descent anyway):
    // then a negative decrement says nothing about convergence (a cube
    // stretched 30 % stopped at a 10 N residual).
    const double decrement = decrement_;
    // A negative decrement says the old factor is indefinite along g (LDL^T
    // accepts such matrices), not that q is converged: with it, solves of
    // the friction-0.5 O-ring stopped at a residual of 1e6 N.
    if (!(decrement >= 0))
        return false;
    if (linesearch::negligibleAgainst(decrement, value))
        return true;
    // The physical rule: the correction still to come, estimated with a
    // factor that has just shown it models H (full step, or a chord step
    // that shrank the decrement by rho), changes the energy by less than
    // the stated tolerance and moves no DOF by more than its length or
    // angle tolerance.
    return decrementTolerance_ > 0 && decrement <= decrementTolerance_ &&
           (correctionTolerance_ <= 0 || chordStep_.lpNorm<Eigen::Infinity>() <= correctionTolerance_);
}

double NewtonMinimizer::acceptedGradient(const Configuration& q) {
    fullGradient_.swap(trialFullGradient_);
    gradient_ = fullGradient_;
    system_.reduce(q, gradient_);
    return freeNorm(gradient_);
}

NewtonMinimizer::StepResult NewtonMinimizer::regularizedStep(Objective& objective, Configuration& q, double& value,
                                                             double& mu, const NewtonSettings& settings,
                                                             NewtonReport& report) {
    if (!hessianAssembled_) {
        system_.linearizeConstraints(q); // the assembler maps slave entries with it
        hessian_.begin();
        objective.hessian(q, hessian_);
    }
    hessianAssembled_ = false;
    system_.addMapStiffness(q, fullGradient_, hessian_);
    hessian_.finish();
    const SparseMatrix& h = hessian_.matrix();
    hessianValues_.assign(h.valuePtr(), h.valuePtr() + h.nonZeros());
    // mu grows tenfold per rejected attempt, starting at 1e-8 (14 attempts: up to 1e5).
    for (int attempt = 0; attempt < 14; ++attempt) {
        const StepResult result = tryStep(objective, q, value, mu, settings, report);
        if (result == StepResult::RegularizedAtRoundoff) {
            // A regularised step below round-off says nothing about the
            // Newton step; a larger mu would only shrink it further. Decide
            // with the plain Newton step.
            mu = 0;
            const StepResult plain = tryStep(objective, q, value, 0.0, settings, report);
            return plain == StepResult::Rejected || plain == StepResult::RegularizedAtRoundoff ? StepResult::Failed
                                                                                               : plain;
        }
        if (result != StepResult::Rejected)
            return result;
        if (!settings.regularize)
            return StepResult::Failed;
        mu = linesearch::ShiftSchedule::raised(mu);
        ++report.regularizedSteps;
    }
    return StepResult::Failed;
}

bool NewtonMinimizer::converged(double residual, double previous, const NewtonSettings& s,
                                const NewtonReport& report) const {
    if (residual <= s.absoluteResidual)
        return true;
    if (s.relativeInitialResidual > 0 && residual <= s.relativeInitialResidual * report.initialResidual)
        return true;
    if (s.relativeSuccessiveResidual > 0 && residual <= s.relativeSuccessiveResidual * previous)
        return true;
    const double correction = freeNorm(step_);
    if (s.absoluteCorrection > 0 && correction <= s.absoluteCorrection)
        return true;
    return s.relativeCorrection > 0 && correction <= s.relativeCorrection * freeNorm(travelled_);
}

NewtonMinimizer::StepResult NewtonMinimizer::tryStep(Objective& objective, Configuration& q, double& value, double mu,
                                                     const NewtonSettings& settings, NewtonReport& report) {
    SparseMatrix& h = const_cast<SparseMatrix&>(hessian_.matrix());
    std::copy(hessianValues_.begin(), hessianValues_.end(), h.valuePtr());
    if (mu > 0) {
        // Marquardt's scaling by |H_ii|, floored so that zero-stiffness DOFs move too.
        diagonal_ = h.diagonal().cwiseAbs();
        const double floor = 1e-8 * std::max(diagonal_.maxCoeff(), 1e-300);
        shift_ = mu * diagonal_.cwiseMax(floor);
        hessian_.addToDiagonal(shift_);
    }

    const LinearSolver::Status fs = linearSolver_.factorize(h, hessian_.patternVersion());
    factorCount_ = linearSolver_.factorizationCount();
    factorMapVersion_ = system_.dofMap().structureVersion();
    factorSize_ = system_.dofCount();
    factorUnregularized_ = fs == LinearSolver::Status::Ok && mu == 0;
    if (fs != LinearSolver::Status::Ok)
        return StepResult::Rejected;
    rhs_ = -gradient_;
    step_.setZero(rhs_.size());
    const LinearSolver::Status ss = linearSolver_.solve(rhs_, step_);
    ++report.linearSolves;
    if (ss != LinearSolver::Status::Ok && ss != LinearSolver::Status::NotConverged)
        return StepResult::Rejected;
    system_.expand(q, step_);
    if (atRoundoff(step_, q)) // converged: q cannot resolve the step
        return mu == 0 ? StepResult::AtRoundoff : StepResult::RegularizedAtRoundoff;

    const double slope = gradient_.dot(step_);
    if (!(slope < 0))
        return StepResult::Rejected; // not a descent direction: H is indefinite here

    // Backtracking from the longest step no surface tunnels through (the
    // step limiters' continuous collision detection), shrinking the step
    // until the energy decreases enough.
    const double longest = system_.safeStepLength(q, step_, 1.0);
    if (!(longest > 0))
        return StepResult::Rejected;
    const linesearch::Backtracking trials{
        .initial = longest, .shrink = settings.lineSearchShrink, .maxTrials = settings.maxLineSearchIterations};
    const std::optional<double> accepted = linesearch::backtrack(trials, [&](double alpha) {
        system_.retract(q, step_, alpha, trial_);
        system_.enforceConstraints(trial_);
        // The gradient with the value: a trial is mostly accepted, and then
        // its gradient is the next residual.
        const double trialValue = objective.valueAndGradient(trial_, trialFullGradient_);
        if (!std::isfinite(trialValue)) {
            if (!sawInvalidTrial_) { // the longest rejected trial: the clearest report
                invalidTrial_.q = trial_.q;
                sawInvalidTrial_ = true;
            }
            return false;
        }
        if (!linesearch::sufficientDecrease(trialValue, value, alpha, slope, settings.armijoCoefficient) &&
            !(linesearch::changeWithinRoundoff(trialValue, value) && trialResidualFalls()))
            return false;
        lastStepFullNewton_ = mu == 0 && alpha == 1.0;
        lastStepChord_ = false;
        stepDecrement_ = -slope;
        travelled_ += alpha * step_;
        step_ *= alpha;
        q.q.swap(trial_.q);
        value = trialValue;
        return true;
    });
    if (accepted)
        return StepResult::Accepted;
    // No trial lowered the energy or the residual, and the decrease the
    // model predicts (the Newton decrement -g.dx) is below the energy's
    // round-off: q is a minimiser as far as the energy can tell. This is
    // how a solve ends when a stiff term (a 3e10 N/m hand) holds the
    // residual at K ulp(x), far above any absolute threshold.
    if (-slope <= linesearch::energyRoundoff(value))
        return mu == 0 ? StepResult::AtRoundoff : StepResult::RegularizedAtRoundoff;
    return StepResult::Rejected;
}

NewtonMinimizer::StepResult NewtonMinimizer::chordStep(Objective& objective, Configuration& q, double& value,
                                                       const NewtonSettings& settings) {
    step_ = chordStep_;
    system_.expand(q, step_);
    if (atRoundoff(step_, q))
        return StepResult::AtRoundoff; // as a full step would be: q cannot resolve it
    const double slope = gradient_.dot(step_);
    if (!(slope < 0))
        return StepResult::Rejected;
    if (system_.safeStepLength(q, step_, 1.0) < 1.0)
        return StepResult::Rejected; // a full Newton step backtracks from the safe length
    system_.retract(q, step_, 1.0, trial_);
    system_.enforceConstraints(trial_);
    const double trialValue = objective.valueAndGradient(trial_, trialFullGradient_);
    if (!std::isfinite(trialValue))
        return StepResult::Rejected;
    if (!linesearch::sufficientDecrease(trialValue, value, 1.0, slope, settings.armijoCoefficient) &&
        !(linesearch::changeWithinRoundoff(trialValue, value) && trialResidualFalls()))
        return StepResult::Rejected;
    lastStepChord_ = true;
    lastStepFullNewton_ = false;
    stepDecrement_ = -slope;
    travelled_ += step_;
    q.q.swap(trial_.q);
    value = trialValue;
    return StepResult::Accepted;
}

bool NewtonMinimizer::trialResidualFalls() {
    // Near the minimum the energy change drowns in round-off: the residual decides.
    trialGradient_ = trialFullGradient_;
    system_.reduce(trial_, trialGradient_);
    return freeNorm(trialGradient_) < freeNorm(gradient_);
}

std::string NewtonMinimizer::failureReport(Objective& objective, const Configuration& q, const std::string& why) {
    objective.gradient(q, gradient_);
    system_.reduce(q, gradient_);
    int worst = 0;
    for (int i = 0; i < gradient_.size(); ++i)
        if (std::abs(gradient_[i]) > std::abs(gradient_[worst]))
            worst = i;
    std::string text = why + "; residual " + text::formatDouble(freeNorm(gradient_));
    if (gradient_.size() > 0)
        text += "; largest at " + system_.describeDof(worst) + " (" + text::formatDouble(gradient_[worst]) +
                "): " + objective.explainResidual(q, worst);
    return text;
}

} // namespace flexgraph
