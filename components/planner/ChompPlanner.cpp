/// ChompPlanner: see ChompPlanner.h.

#include "components/planner/ChompPlanner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/SparseCholesky>

#include "components/controller/HandController.h"
#include "components/planner/Planner.h"
#include "components/planner/PlannerSupport.h"
#include "components/trajectory/TrajectoryFile.h"
#include "framework/core/MultiLink.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/MechanicalSystem.h"
#include "framework/solvers/LineSearch.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/solvers/NewtonMinimizer.h"
#include "framework/solvers/Objectives.h"

namespace flexgraph {

using chomp::Evaluation;
using chomp::Waypoints;

void ChompPlanner::init(InitContext& ctx) {
    linearSolver_ = &resolveDependency(ctx, *this, l_linearSolver, "linearSolver");
    if (l_hands.targets().empty())
        throw ComponentError("no hands: set hands=\"@path/to/HandController ...\"");
    for (HandController* h : l_hands.targets())
        ctx.require(*h);
    if (d_keepCriteria.value() && l_criteria.targets().empty())
        throw ComponentError("keepCriteria=\"true\" needs criteria=\"@path/to/criterion ...\"");
    try {
        endTime_ = planning::planEndTime(l_hands.targets(), d_startTime.value(), d_endTime.value());
    } catch (const std::invalid_argument& e) {
        throw ComponentError(e.what());
    }
}

MechanicalSystem& ChompPlanner::systemOfHands(CompiledScene& scene) const {
    try {
        return planning::systemOfHands(scene, l_hands.targets());
    } catch (const std::runtime_error& e) {
        throw SceneError(location(), path(), e.what());
    }
}

void ChompPlanner::setUp(CompiledScene& scene) {
    MechanicalSystem& system = systemOfHands(scene);
    system_ = &system;
    newton_ = std::make_unique<NewtonMinimizer>(system, *linearSolver_);
    objective_ = std::make_unique<StaticObjective>(system);
    settings_.maxIterations = static_cast<int>(d_newtonIterations.value());
    settings_.absoluteResidual = d_residualTolerance.value();
    settings_.relativeInitialResidual = 0;
    system.gather(q0_, v0_);

    const int n = static_cast<int>(d_waypoints.value());
    dt_ = (endTime_ - d_startTime.value()) / (n + 1);
    times_.resize(n + 2);
    for (int k = 0; k <= n + 1; ++k)
        times_[k] = d_startTime.value() + k * dt_;
    times_.back() = endTime_;
    metric_.build(n, dt_, d_smoothnessWeight.value());

    const auto& hands = l_hands.targets();
    initial_.clear();
    start_.resize(3 * hands.size());
    end_.resize(3 * hands.size());
    for (std::size_t h = 0; h < hands.size(); ++h) {
        const Trajectory& path = hands[h]->trajectory();
        initial_.push_back(path.keyframes());
        start_.segment<3>(3 * h) = path.evaluate(times_.front()).pose.center.transpose();
        end_.segment<3>(3 * h) = path.evaluate(times_.back()).pose.center.transpose();
    }
}

/// Each hand's keyframes for waypoints x: the initial keyframes before t_0
/// and after t_end, and the waypoints between, oriented as the initial path.
std::vector<Keyframes> ChompPlanner::keyframes(const Waypoints& x) const {
    std::vector<Keyframes> out;
    const auto& hands = l_hands.targets();
    for (std::size_t h = 0; h < hands.size(); ++h) {
        const Keyframes& old = initial_[h];
        const KeyframeCurve initialPath(old, hands[h]->trajectory().curve().interpolation());
        Keyframes k{old.hand.empty() ? hands[h]->label() : old.hand, old.kind, {}, {}};
        for (std::size_t i = 0; i < old.times.size() && old.times[i] < times_.front(); ++i) {
            k.times.push_back(old.times[i]);
            k.poses.push_back(old.poses[i]);
        }
        for (std::size_t j = 0; j < times_.size(); ++j) {
            Rigid3 pose = initialPath.evaluate(times_[j]).pose;
            if (j > 0 && j + 1 < times_.size())
                pose.center = x.row(static_cast<Index>(j - 1)).segment<3>(3 * h).transpose();
            k.times.push_back(times_[j]);
            k.poses.push_back(pose);
        }
        for (std::size_t i = 0; i < old.times.size(); ++i)
            if (old.times[i] > times_.back()) {
                k.times.push_back(old.times[i]);
                k.poses.push_back(old.poses[i]);
            }
        out.push_back(std::move(k));
    }
    return out;
}

void ChompPlanner::useKeyframes(const std::vector<Keyframes>& k) const {
    for (std::size_t h = 0; h < k.size(); ++h)
        l_hands.targets()[h]->trajectory().replaceKeyframes(k[h]);
}

/// The static equilibrium at time t from q (updated), friction anchored at
/// q; returns Pi* (J), or +infinity with e.failure set.
double ChompPlanner::solveWaypoint(double t, Configuration& q, Evaluation& e) {
    system_->setTime(t);
    system_->beginStep(q, dt_);
    const NewtonReport r = newton_->minimize(*objective_, q, settings_);
    e.newtonIterations += r.iterations;
    if (!r.converged) {
        e.failure = "the static solve at t = " + text::formatDouble(t) + " s failed: " + r.failure;
        return std::numeric_limits<double>::infinity();
    }
    return objective_->value(q);
}

Evaluation ChompPlanner::evaluate(const Waypoints& x) {
    Evaluation e;
    useKeyframes(keyframes(x));
    e.gradient = Waypoints::Zero(x.rows(), x.cols());
    Configuration q = q0_;
    for (std::size_t k = 0; k < times_.size(); ++k) {
        solveWaypoint(times_[k], q, e);
        if (!e.ok())
            return e;
        const double internal = system_->potentialEnergy(q, 0.0);
        e.states.push_back(q);
        if (k == 0)
            continue;
        if (k + 1 == times_.size()) { // the end pose: fixed, so no gradient with the anchors held
            e.finalEnergy = internal;
            e.energy += d_energyWeight.value() * internal;
            continue;
        }
        e.energy += d_energyWeight.value() * internal;
        addEnergyGradient(k, q, e);
        if (!e.ok())
            return e;
    }
    e.smoothness = metric_.cost(start_, x, end_);
    metric_.addGradient(start_, x, end_, e.gradient);
    e.cost = e.smoothness + e.energy;
    return e;
}

void ChompPlanner::addEnergyGradient(std::size_t k, const Configuration& q, Evaluation& e) {
    const double we = d_energyWeight.value();
    if (we == 0)
        return;
    // f_ext = f(load 1) - f(load 0): gravity and the other external loads.
    loads_.setZero(system_->dofCount());
    internal_.setZero(system_->dofCount());
    system_->addForce(q, loads_, 1.0);
    system_->addForce(q, internal_, 0.0);
    loads_ -= internal_;
    objective_->gradient(q, gradient_);
    system_->reduce(q, loads_);
    hessian_.configure(system_->dofMap());
    hessian_.begin();
    objective_->hessian(q, hessian_);
    system_->addMapStiffness(q, gradient_, hessian_);
    hessian_.finish();
    LinearSolver::Status s = linearSolver_->factorize(hessian_.matrix(), hessian_.patternVersion());
    if (s == LinearSolver::Status::Ok)
        s = linearSolver_->solve(loads_, response_);
    if (s != LinearSolver::Status::Ok) {
        e.failure = "the equilibrium's sensitivity at t = " + text::formatDouble(times_[k]) +
                    " s could not be solved: " + linearSolver_->lastMessage();
        return;
    }
    system_->publish(q, DofVector::Zero(system_->dofCount()));
    const auto& hands = l_hands.targets();
    for (std::size_t h = 0; h < hands.size(); ++h) {
        const Vec3 feedback = hands[h]->feedback(times_[k]).head<3>();
        const Vec3 sensitivity =
            hands[h]->linearStiffness().cwiseProduct(response_.segment<3>(hands[h]->translationDof()));
        e.gradient.row(static_cast<Index>(k - 1)).segment<3>(3 * h) += we * (sensitivity - feedback).transpose();
    }
}

nlohmann::json ChompPlanner::iterationRecord(int iteration, const Evaluation& e, double step, double alpha) const {
    return {{"iteration", iteration},
            {"cost", e.cost},
            {"smoothness", e.smoothness},
            {"energy", e.energy},
            {"finalEnergy", e.finalEnergy},
            {"gradientMetricNorm", std::sqrt(std::max(0.0, metric_.dualNorm2(e.gradient)))},
            {"largestWaypointMove", step},
            {"stepLength", alpha},
            {"newtonIterations", e.newtonIterations}};
}

Waypoints ChompPlanner::initialWaypoints() const {
    const Index n = static_cast<Index>(times_.size()) - 2;
    Waypoints x(n, start_.size());
    for (std::size_t h = 0; h < l_hands.targets().size(); ++h) {
        const KeyframeCurve path(initial_[h], l_hands.targets()[h]->trajectory().curve().interpolation());
        for (Index k = 0; k < n; ++k)
            x.row(k).segment<3>(3 * h) = path.evaluate(times_[k + 1]).pose.center.transpose();
    }
    return x;
}

void ChompPlanner::tearDown() {
    useKeyframes(initial_);
    system_->setTime(times_.front());
    system_->publish(q0_, v0_);
}

nlohmann::json ChompPlanner::outcome(const Evaluation& e) const {
    nlohmann::json out = nlohmann::json::object();
    if (!e.ok() || e.states.empty())
        return out;
    system_->publish(e.states.back(), DofVector::Zero(system_->dofCount()));
    for (const ResultReporter* criterion : l_criteria.targets())
        out[dynamic_cast<const Component&>(*criterion).path()] = criterion->result();
    return out;
}

bool ChompPlanner::meetsCriteria(const Evaluation& e) const {
    if (!e.ok() || e.states.empty())
        return false;
    system_->publish(e.states.back(), DofVector::Zero(system_->dofCount()));
    for (const ResultReporter* criterion : l_criteria.targets())
        if (criterion->success() != true)
            return false;
    return true;
}

void ChompPlanner::recordOutcomes(nlohmann::json& report, const nlohmann::json& initial, const Evaluation& e) const {
    if (l_criteria.targets().empty())
        return;
    report["initial"]["outcome"] = initial;
    report["final"]["outcome"] = outcome(e);
}

/// Armijo backtracking from step length alpha, down to a largest waypoint
/// move of stepTolerance (default 1 um): below that no waypoint moves measurably, and the gradient no
/// longer predicts U (contact and friction make the equilibria path
/// dependent), so the search stops there. With keepCriteria a trial must
/// also meet the criteria at its end equilibrium.
double ChompPlanner::lineSearch(const Waypoints& x, const Waypoints& direction, double slope, double alpha,
                                const Evaluation& current, Evaluation& trial, bool& atBoundary) {
    const double floor = d_stepTolerance.value() > 0 ? d_stepTolerance.value() : 1e-6;
    const double minimumAlpha = floor / std::max(1e-300, direction.cwiseAbs().maxCoeff());
    const linesearch::Backtracking trials{.initial = alpha, .smallest = minimumAlpha};
    const std::optional<double> accepted = linesearch::backtrack(trials, [&](double length) {
        trial = evaluate(x + length * direction);
        const bool decrease = trial.ok() && linesearch::sufficientDecrease(trial.cost, current.cost, length, slope,
                                                                           linesearch::armijoCoefficient);
        const bool feasible = !d_keepCriteria.value() || meetsCriteria(trial);
        if (decrease && feasible)
            return true;
        atBoundary = decrease && !feasible;
        return false;
    });
    return accepted.value_or(0);
}

/// Why the descent stops after a line search that found no step.
void ChompPlanner::noStep(int iteration, bool atBoundary, double slope, PlanResult& result) const {
    const std::string norm = text::formatDouble(std::sqrt(std::max(0.0, -slope)));
    if (atBoundary) {
        result.converged = true;
        result.report["convergence"] = "criteria boundary: the covariant step lowers U but fails the criteria at "
                                       "every trial length down to the step floor (metric gradient norm " +
                                       norm + ")";
    } else if (d_stepTolerance.value() > 0) {
        result.converged = true;
        result.report["convergence"] =
            "step tolerance: no step moving a waypoint by stepTolerance or more lowers U (metric gradient norm " +
            norm + ")";
    } else {
        result.failure = "the line search found no decrease of U at iteration " + std::to_string(iteration) +
                         " (steps down to the 1 um floor tried); the metric gradient norm is " + norm;
    }
}

double ChompPlanner::descend(Waypoints& x, Evaluation& current, PlanResult& result, nlohmann::json& history) {
    double fraction = 1.0; // of the first trial's step length, halved by failed trials and doubled by accepted ones
    for (int it = 1; current.ok() && result.failure.empty() && it <= static_cast<int>(d_iterations.value()); ++it) {
        const Waypoints direction = -metric_.solve(current.gradient);
        const double slope = (current.gradient.array() * direction.array()).sum();
        if (std::sqrt(std::max(0.0, -slope)) <= d_tolerance.value()) {
            result.converged = true;
            result.report["convergence"] = "metric gradient norm below tolerance";
            break;
        }
        // CHOMP's bounded step: the covariant step, scaled so that no waypoint moves more than maxStep.
        const double largest = direction.cwiseAbs().maxCoeff();
        const double fullStep = d_maxStep.value() > 0 ? std::min(1.0, d_maxStep.value() / largest) : 1.0;
        Evaluation trial;
        bool atBoundary = false;
        const double alpha = lineSearch(x, direction, slope, fraction * fullStep, current, trial, atBoundary);
        if (alpha == 0) {
            noStep(it, atBoundary, slope, result);
            break;
        }
        const double change = current.cost - trial.cost;
        x += alpha * direction;
        history.push_back(iterationRecord(it, trial, alpha * largest, alpha));
        current = std::move(trial);
        if (change <= d_relativeTolerance.value() * std::abs(current.cost)) {
            result.converged = true;
            result.report["convergence"] = "relative decrease of U below relativeTolerance";
            break;
        }
        fraction = std::min(1.0, 2 * alpha / fullStep);
    }
    return fraction;
}

PlanResult ChompPlanner::plan(CompiledScene& scene) {
    const auto clockStart = std::chrono::steady_clock::now();
    setUp(scene);
    Waypoints x = initialWaypoints();

    PlanResult result;
    Evaluation current = evaluate(x);
    result.report["initial"] = iterationRecord(0, current, 0, 0);
    const nlohmann::json initialOutcome = outcome(current);
    if (d_keepCriteria.value() && !meetsCriteria(current))
        result.failure =
            "keepCriteria: the initial path's end equilibrium does not meet the criteria " + initialOutcome.dump();
    nlohmann::json history = nlohmann::json::array();
    history.push_back(result.report["initial"]);
    const double fraction = descend(x, current, result, history);
    if (result.converged && !l_criteria.targets().empty() && !meetsCriteria(current)) {
        result.converged = false;
        result.failure = "the plan's end equilibrium does not meet the criteria " + outcome(current).dump();
    }
    if (!current.ok())
        result.failure = current.failure;
    else if (!result.converged && result.failure.empty())
        result.failure = "not converged in " + std::to_string(d_iterations.value()) + " iterations";

    result.trajectory = keyframes(x);
    if (!result.converged)
        result.report["bestIterate"] = nlohmann::json::parse(formatTrajectoryJson(result.trajectory));
    result.report["planner"] = path();
    result.report["method"] = "CHOMP";
    result.report["waypoints"] = static_cast<int>(d_waypoints.value());
    result.report["iterations"] = static_cast<int>(history.size()) - 1;
    result.report["history"] = std::move(history);
    result.report["final"] = iterationRecord(result.report["iterations"].get<int>(), current, 0, fraction);
    recordOutcomes(result.report, initialOutcome, current);
    result.report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();

    tearDown();
    return result;
}

namespace {
const bool registered = registerComponent<ChompPlanner>(
    {.tag = "ChompPlanner",
     .description = "CHOMP on the hands' waypoints: smoothness plus the scene's equilibrium energy (elastic, "
                    "gravity, obstacle penalty) from quasi-static solves; writes a Trajectory file"});

} // namespace
} // namespace flexgraph
