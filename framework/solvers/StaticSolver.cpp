/// StaticSolver: each step finds the equilibrium of the system at the step's
/// end time, by minimising its potential energy with Newton. When Newton
/// fails at full load, the external loads (gravity, constant forces) are
/// applied in increments chosen automatically, as CalculiX does: the user
/// needs no load stepping of their own.

#include <algorithm>
#include <array>

#include "framework/core/Messages.h"
#include "framework/core/ObjectFactory.h"
#include "framework/solvers/NewtonSolverBase.h"
#include "framework/solvers/Objectives.h"

namespace flexgraph {

namespace {

class StaticSolver final : public NewtonSolverBase {
public:
    // SOFA v23 attributes; with newtonSolver set they belong on the NewtonRaphsonSolver.
    Data<unsigned> d_newtonIterations{this, "newton_iterations", 50, "maximum Newton iterations (SOFA v23)",
                                      rules::positive<unsigned>()};
    Data<double> d_absResidual{this, "absolute_residual_tolerance_threshold", 1e-10,
                               "stop when |residual| falls below this; <= 0 is off (SOFA v23)"};
    Data<double> d_relResidual{this, "relative_residual_tolerance_threshold", 1e-9,
                               "stop when |residual| / |initial residual| falls below this; <= 0 is off"};
    Data<double> d_absCorrection{this, "absolute_correction_tolerance_threshold", 0.0,
                                 "stop when |dx| falls below this; <= 0 is off"};
    Data<double> d_relCorrection{this, "relative_correction_tolerance_threshold", 0.0,
                                 "stop when |dx| / |displacement so far| falls below this; <= 0 is off"};
    Data<bool> d_divergeOnGrowth{this, "should_diverge_when_residual_is_growing", false,
                                 "fail as soon as an iteration increases the residual"};
    Data<std::string> d_loadStepping{this, "loadStepping", "auto",
                                     "auto: if Newton fails at full load, step the external loads "
                                     "with adaptive increments; off: fail instead",
                                     rules::oneOf({"auto", "off"})};
    Data<double> d_minLoadIncrement{this, "minLoadIncrement", 1e-4,
                                    "smallest load increment before the solve is declared failed",
                                    rules::inRange(1e-12, 1.0)};

    void init(InitContext& ctx) override {
        NewtonSolverBase::init(ctx);
        if (l_newton.get() != nullptr) {
            const std::array<const BaseData*, 5> legacy = {&d_newtonIterations, &d_absResidual, &d_relResidual,
                                                           &d_absCorrection, &d_relCorrection};
            for (const BaseData* f : legacy)
                if (f->isSet())
                    throw ComponentError("'" + f->name() +
                                         "' cannot be combined with newtonSolver; set the thresholds on " +
                                         l_newton.get()->path());
        }
    }

    void setup(MechanicalSystem& system) override {
        NewtonSolverBase::setup(system);
        objective_ = std::make_unique<StaticObjective>(system);
    }

    StepReport solve(double t, double dt) override {
        system_->setTime(t + dt);
        system_->gather(q_, v_);
        start_.q = q_.q;
        StepReport step;
        objective_->setLoadFactor(1.0);
        NewtonReport r = runNewton(*objective_, q_);
        accumulate(step, r);
        if (!r.converged && d_loadStepping.value() == "auto" && hasExternalLoads()) {
            q_.q = start_.q;
            r = stepLoad(step);
        }
        step.converged = r.converged;
        step.residual = r.finalResidual;
        if (!r.converged)
            step.failure = r.failure;
        v_.setZero(system_->dofCount());
        system_->publish(q_, v_);
        return step;
    }

protected:
    NewtonSettings newtonSettings() const override {
        if (newton_ != nullptr)
            return NewtonSolverBase::newtonSettings();
        NewtonSettings s = NewtonSolverBase::newtonSettings();
        const auto threshold = [](double v) {
            return v > 0 ? v : 0.0;
        };
        s.maxIterations = static_cast<int>(d_newtonIterations.value());
        s.absoluteResidual = threshold(d_absResidual.value());
        s.relativeInitialResidual = threshold(d_relResidual.value());
        s.absoluteCorrection = threshold(d_absCorrection.value());
        s.relativeCorrection = threshold(d_relCorrection.value());
        s.failOnResidualGrowth = d_divergeOnGrowth.value();
        return s;
    }

protected:
    Objective& stepObjective() override { return *objective_; }

private:
    bool hasExternalLoads() const {
        return std::any_of(system_->forceFields.begin(), system_->forceFields.end(),
                           [](const ForceField* f) { return f->loadKind() == ForceField::LoadKind::External; });
    }

    static void accumulate(StepReport& step, const NewtonReport& r) {
        step.newtonIterations += r.iterations;
        step.linearSolves += r.linearSolves;
    }

    /// Continuation in the load factor from 0 to 1, halving the increment on
    /// failure and doubling it after quick convergence.
    NewtonReport stepLoad(StepReport& step) {
        double lambda = 0, increment = 0.25;
        objective_->setLoadFactor(0.0);
        NewtonReport r = runNewton(*objective_, q_);
        accumulate(step, r);
        if (!r.converged)
            return r;
        while (lambda < 1.0) {
            const double target = std::min(1.0, lambda + increment);
            objective_->setLoadFactor(target);
            trial_.q = q_.q;
            r = runNewton(*objective_, trial_);
            accumulate(step, r);
            ++step.loadIncrements;
            if (r.converged) {
                q_.q.swap(trial_.q);
                lambda = target;
                if (r.iterations <= 6)
                    increment *= 2;
                continue;
            }
            increment *= 0.5;
            if (increment < d_minLoadIncrement.value()) {
                r.failure = "load stepping stalled at load factor " + text::formatDouble(lambda) +
                            " (increment below minLoadIncrement): " + r.failure;
                return r;
            }
        }
        return r;
    }

    std::unique_ptr<StaticObjective> objective_;
    Configuration q_, start_, trial_;
    DofVector v_;
};

const bool registered = registerComponent<StaticSolver>(
    {.tag = "StaticSolver",
     .description = "Static equilibrium per step: Newton on the potential energy with line search, "
                    "regularisation and automatic load stepping"});

} // namespace
} // namespace flexgraph
