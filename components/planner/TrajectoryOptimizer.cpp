/// TrajectoryOptimizer: set-up, start and output (TrajectoryOptimizer.h);
/// the Newton solver is in TrajectoryNewton.cpp.

#include "components/planner/TrajectoryOptimizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "components/planner/PlannerSupport.h"
#include "components/trajectory/TrajectoryFile.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/solvers/LineSearch.h"

namespace flexgraph {

using trajopt::SampleModel;

void TrajectoryOptimizer::init(InitContext& ctx) {
    if (l_hands.targets().empty())
        throw ComponentError("no hands: set hands=\"@path/to/HandController ...\"");
    for (HandController* h : l_hands.targets())
        ctx.require(*h);
    if (d_samples.value() < 2)
        throw ComponentError("nbSamples = " + std::to_string(d_samples.value()) +
                             ": the plan needs T >= 2 samples (the start and the end)");
    try {
        endTime_ = planning::planEndTime(l_hands.targets(), d_startTime.value(), d_endTime.value());
    } catch (const std::invalid_argument& e) {
        throw ComponentError(e.what());
    }
}

MechanicalSystem& TrajectoryOptimizer::systemOfHands(CompiledScene& scene) const {
    try {
        return planning::systemOfHands(scene, l_hands.targets());
    } catch (const std::runtime_error& e) {
        throw SceneError(location(), path(), e.what());
    }
}

/// The unknowns: each hand's translation, and every free DOF of the other
/// states. A hand's other DOFs (its orientation) are held.
void TrajectoryOptimizer::buildPartition() {
    const MechanicalSystem& s = *system_;
    trajopt::Partition& p = partition_;
    p = {};
    std::set<const MechanicalState*> handStates;
    for (const HandController* h : l_hands.targets()) {
        const MechanicalState* state = h->states().front();
        handStates.insert(state);
        const int dof = h->translationDof();
        const int point = (dof - state->layout().dofOffset) / dofSize(state->kind());
        const int coord = state->layout().coordOffset + coordSize(state->kind()) * point;
        for (int a = 0; a < 3; ++a) {
            if (!s.dofMap().isFree(dof + a))
                throw SceneError(location(), path(),
                                 "the hand " + h->path() + " is not free to move: " + s.describeDof(dof + a) +
                                     " is fixed or slaved");
            p.handDofs.push_back(dof + a);
            p.handCoords.push_back(coord + a);
        }
    }
    p.objectSlot.assign(static_cast<std::size_t>(s.dofCount()), -1);
    p.handSlot.assign(static_cast<std::size_t>(s.dofCount()), -1);
    for (std::size_t k = 0; k < p.handDofs.size(); ++k)
        p.handSlot[static_cast<std::size_t>(p.handDofs[k])] = static_cast<int>(k);
    for (int d = 0; d < s.dofCount(); ++d)
        if (s.dofMap().isFree(d) && handStates.count(s.stateOfDof(d)) == 0) {
            p.objectSlot[static_cast<std::size_t>(d)] = p.objectCount();
            p.objectDofs.push_back(d);
        }
}

/// Every hand must hold object DOFs (a grasp active at startTime), and its
/// state must sit at x_S, where the grasp closed on the object's nodes.
void TrajectoryOptimizer::checkGrasps() const {
    const DofMap& map = system_->dofMap();
    const auto& hands = l_hands.targets();
    for (std::size_t h = 0; h < hands.size(); ++h) {
        const MechanicalState* state = hands[h]->states().front();
        const int begin = state->layout().dofOffset, end = begin + state->dofCount();
        bool holds = false;
        for (int d = 0; d < map.size() && !holds; ++d)
            for (const DofMap::Term* t = map.termsBegin(d); map.role(d) == DofMap::Role::Slave && t != map.termsEnd(d);
                 ++t)
                holds = holds || (t->master >= begin && t->master < end);
        if (!holds)
            throw SceneError(location(), path(),
                             "the hand " + hands[h]->path() + " grasps nothing at startTime " +
                                 text::formatDouble(d_startTime.value()) + " s: add a GraspConstraint with hand=\"@" +
                                 state->path() + "\"");
        Vec3 held;
        for (int a = 0; a < 3; ++a)
            held[a] = q0_.q[static_cast<std::size_t>(partition_.handCoords[3 * h + static_cast<std::size_t>(a)])];
        const Vec3 start = yInit_.row(0).segment<3>(static_cast<Index>(3 * h)).transpose();
        if ((start - held).norm() > d_poseTolerance.value())
            throw SceneError(location(), path(),
                             "the start pose of " + hands[h]->path() + " (its trajectory at " +
                                 text::formatDouble(d_startTime.value()) + " s: " + text::formatDouble(start.x()) +
                                 " " + text::formatDouble(start.y()) + " " + text::formatDouble(start.z()) +
                                 ") does not match the hand state " + state->path() +
                                 " that holds the grasped nodes (" + text::formatDouble(held.x()) + " " +
                                 text::formatDouble(held.y()) + " " + text::formatDouble(held.z()) +
                                 "): the distance exceeds poseTolerance");
    }
}

void TrajectoryOptimizer::setUp(CompiledScene& scene) {
    system_ = &systemOfHands(scene);
    system_->setTime(d_startTime.value());
    system_->gather(q0_, v0_);
    buildPartition();

    terms_ = {};
    for (const ForceField* f : system_->forceFields) {
        if (dynamic_cast<const HandController*>(f) != nullptr)
            continue;
        if (const auto* c = dynamic_cast<const ObstacleContact*>(f))
            terms_.contacts.push_back(c);
        else
            terms_.elastic.push_back(f);
    }
    terms_.elasticWeight = d_elasticWeight.value();
    terms_.penaltyWeight = d_penaltyWeight.value();
    path_.lengthWeight = d_lengthWeight.value();
    path_.epsilon = d_lengthEpsilon.value();
    path_.deviationWeight = d_deviationWeight.value();

    const int T = static_cast<int>(d_samples.value());
    times_.resize(static_cast<std::size_t>(T));
    for (int k = 0; k < T; ++k)
        times_[static_cast<std::size_t>(k)] = d_startTime.value() + (endTime_ - d_startTime.value()) * k / (T - 1);
    times_.back() = endTime_;

    const auto& hands = l_hands.targets();
    initial_.clear();
    const Index m = static_cast<Index>(3 * hands.size());
    yInit_.resize(T, m);
    for (std::size_t h = 0; h < hands.size(); ++h) {
        const Trajectory& path = hands[h]->trajectory();
        initial_.push_back(path.keyframes());
        const Vec3 xs = path.evaluate(times_.front()).pose.center, xe = path.evaluate(times_.back()).pose.center;
        for (int k = 0; k < T; ++k) {
            const double s = static_cast<double>(k) / (T - 1);
            yInit_.row(k).segment<3>(static_cast<Index>(3 * h)) = ((1 - s) * xs + s * xe).transpose();
        }
    }
    checkGrasps();
    samples_.clear();
    for (int k = 0; k < T; ++k)
        samples_.push_back(std::make_unique<SampleModel>(*system_, partition_, terms_));
    q_.assign(static_cast<std::size_t>(T), q0_);
    trialQ_.assign(static_cast<std::size_t>(T), q0_);
    trial_.assign(static_cast<std::size_t>(T), 0.0);
    y_ = yInit_;
}

/// A Rigid3d hand's orientation at sample k: its initial trajectory's.
void TrajectoryOptimizer::orientHands(Configuration& q, std::size_t k) const {
    const auto& hands = l_hands.targets();
    for (std::size_t h = 0; h < hands.size(); ++h) {
        const MechanicalState* state = hands[h]->states().front();
        if (state->kind() != StateKind::Rigid3)
            continue;
        const KeyframeCurve initialPath(initial_[h], hands[h]->trajectory().curve().interpolation());
        const Quat r = initialPath.evaluate(times_[k]).pose.orientation;
        const int coord = partition_.handCoords[3 * h];
        q.q[static_cast<std::size_t>(coord + 3)] = r.x();
        q.q[static_cast<std::size_t>(coord + 4)] = r.y();
        q.q[static_cast<std::size_t>(coord + 5)] = r.z();
        q.q[static_cast<std::size_t>(coord + 6)] = r.w();
    }
}

void TrajectoryOptimizer::placeHands(const Eigen::MatrixXd& y) {
    y_ = y;
    for (std::size_t k = 0; k < q_.size(); ++k) {
        orientHands(q_[k], k);
        samples_[k]->placeHands(q_[k], y.row(static_cast<Index>(k)).transpose());
    }
}

/// Quasi-static continuation: sample k's object from sample k - 1's
/// equilibrium, the hands at their straight-path positions.
bool TrajectoryOptimizer::initialise(std::string& failure) {
    y_ = yInit_;
    Configuration q = q0_;
    for (std::size_t k = 0; k < q_.size(); ++k) {
        orientHands(q, k);
        samples_[k]->placeHands(q, y_.row(static_cast<Index>(k)).transpose());
        q_[k] = q;
        if (!relaxObject(k, d_stageTolerance.value(), failure))
            return false;
        q = q_[k];
    }
    return true;
}

/// Newton on sample k's object DOFs alone, the hands held (the static solve).
bool TrajectoryOptimizer::relaxObject(std::size_t k, double tolerance, std::string& failure) {
    SampleModel& s = *samples_[k];
    const Eigen::VectorXd noHandStep = Eigen::VectorXd::Zero(partition_.handCount());
    Configuration trial;
    for (unsigned it = 0; it < d_staticIterations.value(); ++it) {
        s.assemble(q_[k]);
        if (!std::isfinite(s.value)) {
            failure = "the object's energy at sample " + std::to_string(k + 1) + " is not finite (inverted elements)";
            return false;
        }
        if (s.gz.norm() <= tolerance)
            return true;
        double shift = 0;
        while (!s.factorize(shift))
            shift = linesearch::ShiftSchedule::raised(shift);
        const Eigen::VectorXd dz = s.objectStep(noHandStep);
        const double slope = s.gz.dot(dz);
        const auto decreases = [&](double alpha) {
            s.step(q_[k], dz, noHandStep, alpha, trial);
            return linesearch::sufficientDecrease(s.energy(trial), s.value, alpha, slope,
                                                  linesearch::armijoCoefficient);
        };
        if (!linesearch::backtrack({.smallest = 1e-12}, decreases)) {
            // No decrease is measurable: at round-off the static solve is done.
            if (linesearch::negligibleAgainst(-slope, s.value))
                return true;
            failure = "the static solve of sample " + std::to_string(k + 1) + " (t = " + text::formatDouble(times_[k]) +
                      " s) found no descent; residual " + text::formatDouble(s.gz.norm()) + " N";
            return false;
        }
        q_[k] = trial;
    }
    s.assemble(q_[k]);
    if (s.gz.norm() <= tolerance)
        return true;
    failure = "the static solve of sample " + std::to_string(k + 1) + " did not converge in " +
              std::to_string(d_staticIterations.value()) + " iterations (residual " + text::formatDouble(s.gz.norm()) +
              " N)";
    return false;
}

/// Each hand's keyframes: the initial ones before startTime and after
/// endTime, the samples between, oriented as the initial path.
std::vector<Keyframes> TrajectoryOptimizer::keyframes() const {
    std::vector<Keyframes> out;
    const auto& hands = l_hands.targets();
    for (std::size_t h = 0; h < hands.size(); ++h) {
        const Keyframes& old = initial_[h];
        const KeyframeCurve initialPath(old, hands[h]->trajectory().curve().interpolation());
        Keyframes k{hands[h]->label(), old.kind, {}, {}};
        for (std::size_t i = 0; i < old.times.size() && old.times[i] < times_.front(); ++i) {
            k.times.push_back(old.times[i]);
            k.poses.push_back(old.poses[i]);
        }
        for (std::size_t j = 0; j < times_.size(); ++j) {
            Rigid3 pose = initialPath.evaluate(times_[j]).pose;
            pose.center = y_.row(static_cast<Index>(j)).segment<3>(static_cast<Index>(3 * h)).transpose();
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

void TrajectoryOptimizer::tearDown() {
    system_->setTime(d_startTime.value());
    system_->publish(q0_, v0_);
}

bool TrajectoryOptimizer::optimise(nlohmann::json& history, std::string& failure) {
    double fraction = d_penaltyStart.value();
    setPenaltyFraction(fraction);
    const auto start = std::chrono::steady_clock::now();
    const bool started = initialise(failure);
    startSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!started)
        return false;
    assembleAll();
    history.push_back(record(0, 0, 0));
    for (int stage = 0;; ++stage) {
        const bool last = fraction >= 1.0;
        setPenaltyFraction(fraction);
        assembleAll();
        const std::size_t before = history.size();
        const bool ok = solveStage(last ? d_tolerance.value() : d_stageTolerance.value(), history, failure);
        for (std::size_t i = before; i < history.size(); ++i)
            history[i]["stage"] = stage;
        if (!ok) {
            failure = "stage " + std::to_string(stage) +
                      " (w_p = " + text::formatDouble(fraction * d_penaltyWeight.value()) + "): " + failure;
            return false;
        }
        if (last)
            return true;
        fraction = std::min(1.0, fraction * d_penaltyGrowth.value());
    }
}

PlanResult TrajectoryOptimizer::plan(CompiledScene& scene) {
    const auto clockStart = std::chrono::steady_clock::now();
    setUp(scene);
    PlanResult result;
    std::string failure;
    nlohmann::json history = nlohmann::json::array();
    const bool ok = optimise(history, failure);
    if (!history.empty())
        result.report["initial"] = history.front();
    result.converged = ok;
    result.failure = failure;
    result.trajectory = keyframes();
    if (!result.converged)
        result.report["bestIterate"] = nlohmann::json::parse(formatTrajectoryJson(result.trajectory));
    result.report["planner"] = path();
    result.report["method"] = "TrajectoryOptimizer: Newton on the KKT system, per-sample factorisation, "
                              "block-tridiagonal hand system; element pressures condensed per element";
    result.report["samples"] = d_samples.value();
    result.report["threads"] = d_threads.value();
    result.report["iterations"] = static_cast<int>(history.size()) - (history.empty() ? 0 : 1);
    assembleAll(); // the best iterate (also after a failed start)
    result.report["final"] = record(result.report["iterations"].get<int>(), 0, 0);
    nlohmann::json perSample = nlohmann::json::array();
    for (std::size_t k = 0; k < q_.size(); ++k) {
        const Eigen::VectorXd f = samples_[k]->graspForces();
        perSample.push_back({{"time", times_[k]},
                             {"maxPenetration", samples_[k]->maxPenetration(q_[k])},
                             {"graspForces", std::vector<double>(f.data(), f.data() + f.size())}});
    }
    result.report["perSample"] = std::move(perSample);
    const Eigen::MatrixXd g = handGradient();
    const auto row = [&g](Index k) {
        std::vector<double> out(static_cast<std::size_t>(g.cols()));
        for (Index j = 0; j < g.cols(); ++j)
            out[static_cast<std::size_t>(j)] = g(k, j); // g is column-major: copy the row's entries
        return out;
    };
    result.report["lambdaS"] = row(0); // the force holding the hands at x_S (N)
    result.report["lambdaE"] = row(g.rows() - 1);
    result.report["history"] = std::move(history);
    result.report["timings"] = {{"start", startSeconds_},
                                {"assemble", seconds_[0]},
                                {"factorize", seconds_[1]},
                                {"handSolve", seconds_[2]},
                                {"lineSearch", seconds_[3]}};
    result.report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
    tearDown();
    return result;
}

namespace {
const bool registered = registerComponent<TrajectoryOptimizer>(
    {.tag = "TrajectoryOptimizer",
     .description = "the paper's Section IV trajectory optimisation: T samples of the object (the scene's FEM, "
                    "grasps eliminated) and the hands, path length + deviation + penalty + elastic energy, "
                    "Newton on the KKT system with per-sample factorisations; writes a Trajectory file"});
} // namespace

} // namespace flexgraph
