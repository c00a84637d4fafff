/// EulerImplicitSolver: backward Euler, solved to convergence by Newton on
/// the incremental potential (Objectives.h) rather than SOFA's single
/// linearisation, with Rayleigh damping. A step whose Newton solve fails is
/// split in two, and each half again, up to maxSubSteps pieces.

#include <array>
#include <cmath>
#include <limits>

#include "framework/core/ObjectFactory.h"
#include "framework/solvers/NewtonSolverBase.h"
#include "framework/solvers/Objectives.h"

namespace flexgraph {

namespace {

/// The most pieces a step may be split into: 2^20 (20 halvings), which keeps
/// the piece bookkeeping in a fixed array and a split step's cost finite.
constexpr unsigned maxSubStepsBound = 1u << 20;
constexpr int maxSplitDepth = 20;

Rule<bool> unsupported(const char* what) {
    return {"must be 0", [what](const bool& v) {
                return v ? std::string(what) + " is not supported by flexgraph's EulerImplicitSolver" : std::string();
            }};
}

class EulerImplicitSolver final : public NewtonSolverBase {
public:
    Data<double> d_rayleighStiffness{this, "rayleighStiffness", 0.0,
                                     "Rayleigh damping proportional to stiffness, beta (s)",
                                     rules::nonNegative<double>()};
    Data<double> d_rayleighMass{this, "rayleighMass", 0.0, "Rayleigh damping proportional to mass, alpha (1/s)",
                                rules::nonNegative<double>()};
    Data<double> d_vdamping{this, "vdamping", 0.0, "velocity decay rate: v *= exp(-dt vdamping) after each step (1/s)",
                            rules::nonNegative<double>()};
    Data<unsigned> d_maxSubSteps{this, "maxSubSteps", 64,
                                 "a step whose Newton solve fails is halved until it converges, up to this "
                                 "many pieces, at most 2^20 (flexgraph)",
                                 rules::inRange(1u, maxSubStepsBound)};
    Data<bool> d_firstOrder{this, "firstOrder", false,
                            "SOFA's first-order scheme M q' = f(q) (heat, diffusion): each step minimises "
                            "1/(2h) |q - q0|_M^2 + the potential; Rayleigh damping has no effect in it, as in SOFA"};
    Data<std::string> d_newtonGuess{
        this, "newtonGuess", "extrapolated",
        "where each step's Newton solve starts (flexgraph): 'extrapolated', q0 + h v1 with v1 extrapolated "
        "from the last two steps' velocities (fewer iterations), or 'current', q0 itself: one iteration is then "
        "SOFA's linearised step, and the Rayleigh damping shares the first Hessian's K(q0)",
        rules::oneOf({"extrapolated", "current"})};
    Data<bool> d_computeResidual{this, "computeResidual", false,
                                 "publish each step's final residual in 'residual' (SOFA's field)"};
    Data<double> d_residual{this,
                            "residual",
                            std::numeric_limits<double>::max(),
                            "with computeResidual: |g| over the free DOFs where the last step's Newton solve ended, "
                            "the backward-Euler equations' residual (N, N m; SOFA's is its linear system's)",
                            {},
                            BaseData::Kind::Output};
    Data<bool> d_trapezoidal{this, "trapezoidalScheme", false, "SOFA's trapezoidal variant (not supported)",
                             unsupported("trapezoidalScheme")};
    Data<bool> d_solveConstraint{this, "solveConstraint", false, "SOFA's constraint correction (not supported)",
                                 unsupported("solveConstraint")};

    void init(InitContext& ctx) override {
        NewtonSolverBase::init(ctx);
        startAtCurrent_ = d_newtonGuess.value() == "current";
        if (d_firstOrder.value())
            for (const Data<double>* d : {&d_rayleighMass, &d_rayleighStiffness, &d_vdamping})
                if (d->value() != 0)
                    ctx.diagnostics().notice(location(), path(),
                                             d->name() + " has no effect with firstOrder (SOFA's first-order "
                                                         "system is M - h K)");
    }

    void setup(MechanicalSystem& system) override {
        NewtonSolverBase::setup(system);
        objective_ = std::make_unique<IncrementalPotential>(system);
        objective_->setFirstOrder(d_firstOrder.value());
    }

    StepReport solve(double t, double dt) override {
        system_->gather(q_, v_);
        StepReport report;
        report.subSteps = 0;
        report.converged = advance(t, dt, report);
        system_->publish(q_, v_);
        if (d_computeResidual.value())
            d_residual.setValue(report.residual);
        return report;
    }

protected:
    Objective& stepObjective() override { return *objective_; }

private:
    /// One piece of a split step: it starts at `start` and lasts h; `second`
    /// when it is the later half of its parent.
    struct Piece {
        double start = 0, h = 0;
        bool second = false;
    };

    /// Advances q_, v_ from time t by h. A piece whose Newton solve fails is
    /// replaced by its two halves (while the pieces stay within maxSubSteps),
    /// depth first: the pieces are those of a recursive halving, in the same
    /// order, with the same start times (a later half starts at its parent's
    /// start + 0.5 h), and no allocation.
    bool advance(double t, double h, StepReport& report) {
        std::array<Piece, maxSplitDepth + 1> pieces; // pieces[d]: the piece being solved at depth d
        pieces[0] = {t, h, false};
        int depth = 0;
        while (true) {
            const Piece& piece = pieces[depth];
            qStart_.q = q_.q;
            vStart_ = v_;
            system_->setTime(piece.start + piece.h);
            if (step(piece.h, report)) {
                ++report.subSteps;
                while (depth > 0 && pieces[depth].second) // the parent is done: climb
                    --depth;
                if (depth == 0)
                    return true;
                const Piece& parent = pieces[depth - 1];
                pieces[depth] = {parent.start + 0.5 * parent.h, 0.5 * parent.h, true};
                continue;
            }
            if ((2u << depth) > d_maxSubSteps.value())
                return false;
            q_.q = qStart_.q;
            v_ = vStart_;
            pieces[depth + 1] = {piece.start, 0.5 * piece.h, false};
            ++depth;
        }
    }

    bool step(double h, StepReport& report) {
        objective_->beginStep(q_, v_, h, {d_rayleighMass.value(), d_rayleighStiffness.value()});
        predict(h);
        system_->enforceConstraints(guess_);
        const NewtonReport r = runNewtonFromGuess(*objective_, q_, guess_, guessGradient_);
        report.newtonIterations += r.iterations;
        report.linearSolves += r.linearSolves;
        report.residual = r.finalResidual;
        if (!r.converged) {
            report.failure = r.failure + " (step " + text::formatDouble(h) + " s)";
            return false;
        }
        report.failure.clear();
        previousVelocity_ = v_;
        previousStep_ = h;
        objective_->velocity(q_, v_);
        if (d_vdamping.value() > 0)
            v_ *= std::exp(-h * d_vdamping.value());
        return true;
    }

    /// The Newton start guess_ (newtonGuess "extrapolated"; else q0):
    /// q1 = q0 + h v1 with v1 = v0 + h a1, and a1
    /// predicted by the last step's acceleration (v0 - v_prev) / h_prev, an
    /// error O(h^3) instead of the O(h^2) of q0 + h v0. Newton then ends
    /// after one iteration more often; its solution does not depend on the guess.
    void predict(double h) {
        if (startAtCurrent_) {
            guess_.q = q_.q; // no allocation once sized
            return;
        }
        // The guess goes no further than contact allows (StepLimiter.h):
        // an extrapolation must not carry a surface through another.
        if (previousStep_ > 0 && previousVelocity_.size() == v_.size()) {
            predicted_ = v_ + (h / previousStep_) * (v_ - previousVelocity_);
            system_->zeroFixed(predicted_);
            system_->retract(q_, predicted_, system_->safeStepLength(q_, predicted_, h), guess_);
        } else {
            system_->retract(q_, v_, system_->safeStepLength(q_, v_, h), guess_);
        }
    }

    std::unique_ptr<IncrementalPotential> objective_;
    Configuration q_, qStart_, guess_;
    DofVector v_, vStart_, predicted_;
    DofVector guessGradient_;     ///< the objective's gradient at the guess (with reuseFactorization)
    DofVector previousVelocity_;  ///< v0 of the last converged (sub)step
    double previousStep_ = 0;     ///< its h (s); 0 before the first
    bool startAtCurrent_ = false; ///< newtonGuess is "current", read once in init
};

const bool registered = registerComponent<EulerImplicitSolver>(
    {.tag = "EulerImplicitSolver",
     .description = "Backward Euler with a Newton loop per step, Rayleigh damping and automatic step splitting",
     .aliases = {"EulerImplicit", "ImplicitEulerSolver", "ImplicitEuler", "EulerImplicitIntegrationScheme"}});

} // namespace
} // namespace flexgraph
