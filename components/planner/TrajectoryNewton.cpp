/// TrajectoryOptimizer: the structured Newton solver (TrajectoryOptimizer.h).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "components/planner/TrajectoryOptimizer.h"
#include "framework/core/Text.h"
#include "framework/core/Threads.h"
#include "framework/solvers/LineSearch.h"

namespace flexgraph {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

constexpr double largestShift = 1e8;

} // namespace

/// Runs f(k) for every sample, spread over the threads (sample k on thread
/// k mod threads). Each call touches sample k's data only, and the callers
/// sum results in sample order, so the numbers do not depend on the threads.
template <class F>
void TrajectoryOptimizer::forEachSample(F&& f) const {
    const std::size_t n = samples_.size();
    const std::size_t threads = std::max<std::size_t>(1, std::min<std::size_t>(d_threads.value(), n));
    try {
        runOnThreads(
            threads,
            [&](std::size_t j) {
                for (std::size_t k = j; k < n; k += threads)
                    f(k);
            },
            "the samples");
    } catch (const ComponentError& e) { // a thread that could not start: name this planner
        throw SceneError(location(), path(), e.what());
    }
}

void TrajectoryOptimizer::assembleAll() {
    const auto t = Clock::now();
    forEachSample([this](std::size_t k) { samples_[k]->assemble(q_[k]); });
    seconds_[0] += since(t);
}

/// The gradient in the hands: the samples' reduced gradients plus the path terms'.
Eigen::MatrixXd TrajectoryOptimizer::handGradient() const {
    Eigen::MatrixXd g(y_.rows(), y_.cols());
    for (std::size_t k = 0; k < samples_.size(); ++k)
        g.row(static_cast<Index>(k)) = samples_[k]->gy.transpose();
    path_.addGradient(y_, yInit_, g);
    return g;
}

double TrajectoryOptimizer::residual() const {
    double sum = 0;
    for (const auto& s : samples_)
        sum += s->gz.squaredNorm();
    const Eigen::MatrixXd g = handGradient();
    for (Index k = 1; k + 1 < g.rows(); ++k)
        sum += g.row(k).squaredNorm();
    return std::sqrt(sum);
}

trajopt::Terms TrajectoryOptimizer::terms() const {
    trajopt::Terms t;
    for (std::size_t k = 0; k < samples_.size(); ++k) {
        t.elastic += samples_[k]->elasticEnergy(q_[k]);
        t.penalty += samples_[k]->penaltyEnergy(q_[k]);
    }
    t.length = path_.length(y_);
    t.deviation = path_.deviation(y_, yInit_);
    return t;
}

double TrajectoryOptimizer::maxPenetration() const {
    double p = 0;
    for (std::size_t k = 0; k < samples_.size(); ++k)
        p = std::max(p, samples_[k]->maxPenetration(q_[k]));
    return p;
}

bool TrajectoryOptimizer::newtonStep(double mu, trajopt::Step& step) {
    const std::size_t T = samples_.size();
    const Index m = y_.cols();
    auto t = Clock::now();
    std::vector<char> factorised(T, 0);
    forEachSample([&](std::size_t k) {
        for (double shift = mu; shift <= largestShift; shift = linesearch::ShiftSchedule::raised(shift))
            if (samples_[k]->factorize(shift)) {
                factorised[k] = 1;
                return;
            }
    });
    seconds_[1] += since(t);
    if (std::find(factorised.begin(), factorised.end(), 0) != factorised.end())
        return false;

    t = Clock::now();
    const Eigen::MatrixXd g = handGradient();
    std::vector<Eigen::MatrixXd> diagonal(T), lower(T, Eigen::MatrixXd::Zero(m, m));
    for (std::size_t k = 0; k < T; ++k)
        diagonal[k] = samples_[k]->schur;
    path_.addHessian(y_, diagonal, lower);
    // The interior samples 2..T-1 (indices 1..T-2); the ends are fixed.
    const std::size_t n = T - 2;
    std::vector<Eigen::MatrixXd> d(n), l(n);
    std::vector<Eigen::VectorXd> rhs(n), x;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = i + 1;
        d[i] = diagonal[k];
        if (mu > 0)
            d[i].diagonal() += mu * d[i].diagonal().cwiseAbs().cwiseMax(1e-12);
        l[i] = lower[k];
        rhs[i] = -(g.row(static_cast<Index>(k)).transpose() - samples_[k]->b.transpose() * samples_[k]->aInvG);
    }
    const bool solved = trajopt::solveBlockTridiagonal(d, l, rhs, x);
    seconds_[2] += since(t);
    if (!solved)
        return false;
    step.dy = Eigen::MatrixXd::Zero(static_cast<Index>(T), m);
    for (std::size_t i = 0; i < n; ++i)
        step.dy.row(static_cast<Index>(i + 1)) = x[i].transpose();
    step.dz.resize(T);
    step.slope = 0;
    for (std::size_t k = 0; k < T; ++k) {
        step.dz[k] = samples_[k]->objectStep(step.dy.row(static_cast<Index>(k)).transpose());
        step.slope += samples_[k]->gz.dot(step.dz[k]);
    }
    for (std::size_t k = 1; k + 1 < T; ++k)
        step.slope += g.row(static_cast<Index>(k)).dot(step.dy.row(static_cast<Index>(k)));
    return true;
}

void TrajectoryOptimizer::assembleGlobal(SparseMatrix& lowerHessian, Eigen::VectorXd& gradient) const {
    const std::size_t T = samples_.size();
    const int no = partition_.objectCount();
    const int m = static_cast<int>(y_.cols());
    const int handBase = static_cast<int>(T) * no;
    const auto handRow = [&](std::size_t k) {
        return handBase + (static_cast<int>(k) - 1) * m;
    };
    std::vector<Eigen::MatrixXd> diagonal(T), lower(T, Eigen::MatrixXd::Zero(m, m));
    for (std::size_t k = 0; k < T; ++k)
        diagonal[k] = samples_[k]->c;
    path_.addHessian(y_, diagonal, lower);
    std::vector<Eigen::Triplet<double>> t;
    for (std::size_t k = 0; k < T; ++k) {
        const SparseMatrix& a = samples_[k]->a;
        for (int col = 0; col < a.outerSize(); ++col)
            for (SparseMatrix::InnerIterator it(a, col); it; ++it)
                t.emplace_back(static_cast<int>(k) * no + static_cast<int>(it.row()), static_cast<int>(k) * no + col,
                               it.value());
        if (k == 0 || k + 1 == T)
            continue;
        for (int i = 0; i < no; ++i)
            for (int j = 0; j < m; ++j)
                t.emplace_back(handRow(k) + j, static_cast<int>(k) * no + i, samples_[k]->b(i, j));
        for (int r = 0; r < m; ++r)
            for (int c = 0; c <= r; ++c) {
                t.emplace_back(handRow(k) + r, handRow(k) + c, diagonal[k](r, c));
                if (k >= 2)
                    t.emplace_back(handRow(k) + r, handRow(k - 1) + c, lower[k](r, c));
                if (k >= 2 && c != r)
                    t.emplace_back(handRow(k) + c, handRow(k - 1) + r, lower[k](c, r));
            }
    }
    const int size = handBase + static_cast<int>(T - 2) * m;
    lowerHessian.resize(size, size);
    lowerHessian.setFromTriplets(t.begin(), t.end());
    gradient.resize(size);
    const Eigen::MatrixXd g = handGradient();
    for (std::size_t k = 0; k < T; ++k) {
        gradient.segment(static_cast<Index>(k) * no, no) = samples_[k]->gz;
        if (k > 0 && k + 1 < T)
            gradient.segment(handRow(k), m) = g.row(static_cast<Index>(k)).transpose();
    }
}

Eigen::VectorXd TrajectoryOptimizer::flatten(const trajopt::Step& step) const {
    const std::size_t T = samples_.size();
    const int no = partition_.objectCount();
    const Index m = y_.cols();
    Eigen::VectorXd x(static_cast<Index>(T) * no + static_cast<Index>(T - 2) * m);
    for (std::size_t k = 0; k < T; ++k)
        x.segment(static_cast<Index>(k) * no, no) = step.dz[k];
    for (std::size_t k = 1; k + 1 < T; ++k)
        x.segment(static_cast<Index>(T) * no + static_cast<Index>(k - 1) * m, m) =
            step.dy.row(static_cast<Index>(k)).transpose();
    return x;
}

double TrajectoryOptimizer::valueAlong(const trajopt::Step& step, double alpha) {
    forEachSample([&](std::size_t k) {
        samples_[k]->step(q_[k], step.dz[k], step.dy.row(static_cast<Index>(k)).transpose(), alpha, trialQ_[k]);
        trial_[k] = samples_[k]->energy(trialQ_[k]);
    });
    const Eigen::MatrixXd y = y_ + alpha * step.dy;
    double f = path_.length(y) + path_.deviation(y, yInit_);
    for (double e : trial_)
        f += e;
    return std::isfinite(f) ? f : std::numeric_limits<double>::infinity();
}

void TrajectoryOptimizer::moveTo(const trajopt::Step& step, double alpha) {
    valueAlong(step, alpha);
    std::swap(q_, trialQ_);
    for (std::size_t k = 0; k < samples_.size(); ++k)
        y_.row(static_cast<Index>(k)) = samples_[k]->hands(q_[k]).transpose();
    assembleAll();
}

/// Armijo backtracking on the objective; the accepted trial iterate is left
/// in trialQ_. Returns its value, or +infinity when no step down to 1e-10 decreases it.
double TrajectoryOptimizer::lineSearch(const trajopt::Step& step, double value, double& alpha) {
    const auto t = Clock::now();
    double result = std::numeric_limits<double>::infinity();
    const std::optional<double> accepted = linesearch::backtrack({.smallest = 1e-10}, [&](double trial) {
        const double f = valueAlong(step, trial);
        if (!linesearch::sufficientDecrease(f, value, trial, step.slope, linesearch::armijoCoefficient))
            return false;
        result = f;
        return true;
    });
    alpha = accepted.value_or(0);
    seconds_[3] += since(t);
    return result;
}

nlohmann::json TrajectoryOptimizer::record(int iteration, double alpha, double mu) const {
    const trajopt::Terms t = terms();
    return {{"iteration", iteration},
            {"cost", t.total()},
            {"elastic", t.elastic},
            {"penalty", t.penalty},
            {"length", t.length},
            {"deviation", t.deviation},
            {"kktResidual", residual()},
            {"maxPenetration", maxPenetration()},
            {"stepLength", alpha},
            {"regularization", mu},
            {"penaltyWeight", terms_.penaltyWeight},
            {"seconds", seconds_[0] + seconds_[1] + seconds_[2] + seconds_[3]}};
}

/// Newton iterations at the current penalty weight, from an assembled iterate.
bool TrajectoryOptimizer::solveStage(double tolerance, nlohmann::json& history, std::string& failure) {
    double mu = 0;
    trajopt::Step step;
    for (unsigned it = 1; it <= d_iterations.value(); ++it) {
        const double r = residual();
        if (r <= tolerance)
            return true;
        double value = 0;
        for (const auto& s : samples_)
            value += s->value;
        value += path_.length(y_) + path_.deviation(y_, yInit_);
        double alpha = 0, next = std::numeric_limits<double>::infinity();
        while (!std::isfinite(next)) {
            if (newtonStep(mu, step) && step.slope < 0) {
                next = lineSearch(step, value, alpha);
                if (!std::isfinite(next) && linesearch::negligibleAgainst(-step.slope, value))
                    return true; // no decrease is measurable: converged at round-off
            }
            if (!std::isfinite(next)) {
                mu = linesearch::ShiftSchedule::raised(mu);
                if (mu > largestShift) {
                    failure = "no descent step at iteration " + std::to_string(it) +
                              " even with regularisation 1e8; KKT residual " + text::formatDouble(r) + " N";
                    return false;
                }
            }
        }
        std::swap(q_, trialQ_);
        for (std::size_t k = 0; k < samples_.size(); ++k)
            y_.row(static_cast<Index>(k)) = samples_[k]->hands(q_[k]).transpose();
        assembleAll();
        history.push_back(record(static_cast<int>(history.size()), alpha, mu));
        // Levenberg-Marquardt's update: short steps mean the quadratic model
        // is poor (contacts switching, strong nonlinearity): shift more.
        if (alpha == 1)
            mu = linesearch::ShiftSchedule::lowered(mu);
        else if (alpha < 0.1)
            mu = std::max(1e-6, 10 * mu);
        if (alpha == 1 && linesearch::negligibleAgainst(-step.slope, next))
            return true;
    }
    if (residual() <= tolerance)
        return true;
    failure = "not converged in " + std::to_string(d_iterations.value()) + " Newton iterations (KKT residual " +
              text::formatDouble(residual()) + " N, tolerance " + text::formatDouble(tolerance) + " N)";
    return false;
}

} // namespace flexgraph
