/// BDFOdeSolver: SOFA's fixed-order backward differentiation formula, on the
/// Newton machinery of EulerImplicitSolver.
///
/// BDF-k (BDFCoefficients.h) applied to x' = v and M v' = f(x, v) gives
///
///     x_{n+1} = x^ + h b v_{n+1},        x^ = sum_j a_j x_{n+1-j}
///     M (v_{n+1} - v^) = h b f(x_{n+1}, v_{n+1}),   v^ = sum_j a_j v_{n+1-j}
///
/// which is one backward Euler step of length h b from (x^, v^): the step
/// minimises the same incremental potential (Objectives.h) with q0 = x^,
/// v0 = v^ and h b for h, so the energy-based Newton loop, its line search
/// and its failure reports apply unchanged. Rayleigh damping C = alpha M +
/// beta K is frozen at x^ (backward Euler freezes it at its q0), which for
/// order 1 is x_n: BDF-1 is EulerImplicitSolver bit for bit.
///
/// Start-up, as SOFA's: the order used is min(order, number of known states),
/// so the first step is BDF-1, the second BDF-2, ... History restarts (at
/// order 1) when the state was changed between steps (a controller or a
/// reset wrote it) or the time does not continue. Unequal steps get their
/// own coefficients (variable-step BDF, as SOFA's). Point states only: a
/// linear combination of past orientations is not an orientation.

#include <algorithm>
#include <array>
#include <cmath>

#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/solvers/BDFCoefficients.h"
#include "framework/solvers/NewtonSolverBase.h"
#include "framework/solvers/Objectives.h"

namespace flexgraph {

namespace {

constexpr int historySize = BDFCoefficients::maxOrder; ///< x_n ... x_{n-5}

class BDFOdeSolver final : public NewtonSolverBase {
public:
    Data<unsigned> d_order{this, "order", 1,
                           "order k of the formula, 1 (backward Euler) to 6; the first steps use lower "
                           "orders while the history builds up",
                           rules::inRange(1u, static_cast<unsigned>(BDFCoefficients::maxOrder))};
    Data<double> d_rayleighStiffness{this, "rayleighStiffness", 0.0,
                                     "Rayleigh damping proportional to stiffness, beta (s)",
                                     rules::nonNegative<double>()};
    Data<double> d_rayleighMass{this, "rayleighMass", 0.0, "Rayleigh damping proportional to mass, alpha (1/s)",
                                rules::nonNegative<double>()};
    Data<unsigned> d_currentOrder{this, "currentOrder",
                                  0,    "the order the last step used (lower than order during start-up)",
                                  {},   BaseData::Kind::Output};

    void setup(MechanicalSystem& system) override {
        NewtonSolverBase::setup(system);
        for (const MechanicalState* s : system.states)
            if (!isPointKind(s->kind()))
                throw SceneError(location(), path(),
                                 "the state '" + s->path() + "' is " + stateTemplateName(s->kind()) +
                                     ": BDFOdeSolver advances points (Vec1d, Vec2d, Vec3d) only, a combination "
                                     "of past orientations being no orientation; use EulerImplicitSolver");
        objective_ = std::make_unique<IncrementalPotential>(system);
        for (int k = 0; k < historySize; ++k) {
            positions_[k].q.assign(system.coordCount(), 0.0);
            velocities_[k].setZero(system.dofCount());
        }
        qHat_.q.assign(system.coordCount(), 0.0);
        vHat_.setZero(system.dofCount());
        count_ = 0;
    }

    StepReport solve(double t, double dt) override {
        system_->gather(q_, v_);
        if (!continuesHistory(t))
            restartHistory(t);
        const int order = std::min(static_cast<int>(d_order.value()), count_);
        std::array<double, historySize> past{};
        for (int j = 0; j < order; ++j)
            past[j] = times_[slot(j)];
        const BDFCoefficients c = BDFCoefficients::compute(t + dt, past.data(), order);
        combineHistory(c);
        system_->setTime(t + dt);
        StepReport report;
        if (step(dt, dt * c.b, report)) {
            push(t + dt, dt);
            d_currentOrder.setValue(static_cast<unsigned>(order));
        } else {
            report.failure += " (BDF-" + std::to_string(order) + " step of " + text::formatDouble(dt) + " s)";
        }
        system_->publish(q_, v_);
        return report;
    }

protected:
    Objective& stepObjective() override { return *objective_; }

private:
    /// Index in the ring of the state j steps back (0: the newest, t_n).
    int slot(int j) const { return (head_ + j) % historySize; }

    /// Whether the gathered state is the last one this solver produced, at
    /// time t (the clock counts steps, t = n dt, so the time it stored, a
    /// sum, may differ from t by round-off: t replaces it).
    bool continuesHistory(double t) {
        if (count_ == 0 || std::abs(times_[slot(0)] - t) > 1e-9 * steps_[slot(0)])
            return false;
        if (q_.q != positions_[slot(0)].q || v_ != velocities_[slot(0)])
            return false;
        times_[slot(0)] = t;
        return true;
    }

    void restartHistory(double t) {
        count_ = 0;
        push(t, 0);
    }

    /// Stores (q_, v_) at time t, reached by a step of h (0: none), as the newest state.
    void push(double t, double h) {
        head_ = (head_ + historySize - 1) % historySize;
        positions_[head_].q = q_.q;
        velocities_[head_] = v_;
        times_[head_] = t;
        steps_[head_] = h;
        count_ = std::min(count_ + 1, historySize);
    }

    /// x^ = x_n + sum_{j>=2} a_j (x_{n+1-j} - x_n) (the a_j sum to 1: fixed
    /// DOFs stay exactly where they are) and v^ = sum_j a_j v_{n+1-j}.
    void combineHistory(const BDFCoefficients& c) {
        const std::vector<double>& newest = positions_[slot(0)].q;
        qHat_.q = newest;
        vHat_ = c.a[1] * velocities_[slot(0)];
        for (int j = 2; j <= c.order; ++j) {
            const std::vector<double>& past = positions_[slot(j - 1)].q;
            for (std::size_t i = 0; i < newest.size(); ++i)
                qHat_.q[i] += c.a[j] * (past[i] - newest[i]);
            vHat_ += c.a[j] * velocities_[slot(j - 1)];
        }
    }

    /// The backward Euler step of length hb from (x^, v^), dt being the real step.
    bool step(double dt, double hb, StepReport& report) {
        objective_->beginStep(qHat_, vHat_, hb, {d_rayleighMass.value(), d_rayleighStiffness.value()});
        predict(dt, hb);
        system_->enforceConstraints(guess_);
        const NewtonReport r = runNewtonFromGuess(*objective_, q_, guess_, guessGradient_);
        report.newtonIterations = r.iterations;
        report.linearSolves = r.linearSolves;
        report.residual = r.finalResidual;
        report.converged = r.converged;
        if (!r.converged) {
            report.failure = r.failure;
            return false;
        }
        objective_->velocity(q_, v_);
        return true;
    }

    /// Newton's start: x^ + h b v~, v~ = v_n extrapolated by the last step's
    /// acceleration (EulerImplicitSolver's guess, which it is at order 1).
    void predict(double dt, double hb) {
        if (count_ >= 2) {
            predicted_ = v_ + (dt / steps_[slot(0)]) * (v_ - velocities_[slot(1)]);
            system_->zeroFixed(predicted_);
            system_->retract(qHat_, predicted_, hb, guess_);
        } else {
            system_->retract(qHat_, v_, hb, guess_);
        }
        if (system_->stepLimiters.empty())
            return;
        // The guess goes no further from q_ than contact allows (StepLimiter.h):
        // an extrapolation must not carry a surface through another.
        system_->difference(guess_, q_, guessMotion_);
        const double safe = system_->safeStepLength(q_, guessMotion_, 1.0);
        if (safe < 1.0)
            system_->retract(q_, guessMotion_, safe, guess_);
    }

    std::unique_ptr<IncrementalPotential> objective_;
    Configuration q_, qHat_, guess_;
    DofVector v_, vHat_, predicted_, guessGradient_;
    DofVector guessMotion_; ///< guess_ (-) q_, for the step limiters
    std::array<Configuration, historySize> positions_;
    std::array<DofVector, historySize> velocities_;
    std::array<double, historySize> times_{}; ///< s
    std::array<double, historySize> steps_{}; ///< the step that reached each state (s); 0: none
    int head_ = 0;                            ///< ring index of the newest state
    int count_ = 0;                           ///< states known, at most historySize
};

const bool registered = registerComponent<BDFOdeSolver>(
    {.tag = "BDFOdeSolver",
     .description = "Backward differentiation formula of order 1 to 6 (SOFA's), each step a Newton solve of an "
                    "incremental potential, with Rayleigh damping; lower orders while the history builds up"});

} // namespace
} // namespace flexgraph
