#pragma once
/// Newton's method for minimising an Objective over a system's configurations,
/// made robust for large deformation:
///
///  - the step solves H dx = -g on the free DOFs;
///  - a backtracking line search on the objective (Armijo condition) accepts a
///    fraction of the step; configurations the model rejects (infinite energy,
///    e.g. inverted elements) are backed off from;
///  - when H is not positive definite, dx is not a descent direction, or the
///    line search fails, the step is regularised (Levenberg-Marquardt: H + mu D,
///    D the diagonal of H) with mu raised until a step is accepted and lowered
///    after each success.
///
/// Convergence (any one, each off at 0): |g| <= absoluteResidual; |g| <=
/// relativeInitial |g0|; |g_k| <= relativeSuccessive |g_(k-1)|; |dx| <=
/// absoluteCorrection; |dx| <= relativeCorrection |q (-) q_start|. The norms
/// are Euclidean over the free DOFs, so they mix N and N m on rigid frames.
/// Also converged: a Newton correction at the round-off level of q, since no
/// further iterate can differ (with small time steps the residual's own
/// round-off, eps |q| M / h^2, may exceed any fixed force threshold).
///
/// Optionally (reuseFactorization = rho > 0) an iteration reuses the last
/// factorisation instead of assembling and factorising H again (a chord, or
/// modified Newton, step dx = -H_old^-1 g): only while the Newton decrement
/// g.H_old^-1 g shrank by at least rho over the last iteration, so the
/// iterates still converge fast, and with the same line-search acceptance; a
/// rejected chord step falls back to a full Newton step. A solve also starts
/// with the previous solve's factor (the last time step's) when the linear
/// solver still holds it, unregularised, for the same unknowns; then no
/// Hessian is assembled unless that first chord step fails. After a chord
/// step the round-off decrement test counts only if the step shrank the
/// decrement by rho. The stopping tests are otherwise unchanged, so the
/// solution is the same to the solver's tolerance.

#include <cstdint>
#include <string>
#include <vector>

#include "framework/mechanics/MechanicalSystem.h"
#include "framework/solvers/LineSearch.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/solvers/Objective.h"

namespace flexgraph {

struct NewtonSettings {
    int maxIterations = 25;
    double absoluteResidual = 1e-10;
    double relativeInitialResidual = 1e-10;
    double relativeSuccessiveResidual = 0; ///< stop when |g_k| / |g_(k-1)| falls below (0: off)
    double absoluteCorrection = 0;         ///< stop when |dx| falls below (0: off)
    double relativeCorrection = 0;         ///< stop when |dx| <= this * |q (-) q_start| (0: off)
    bool failOnResidualGrowth = false;     ///< fail as soon as an iteration raises |g|
    int maxLineSearchIterations = 12;
    double lineSearchShrink = 0.5;                            ///< step factor between line-search trials
    double armijoCoefficient = linesearch::armijoCoefficient; ///< sufficient-decrease factor
    bool regularize = true;
    bool restoreOnFailure = false; ///< on failure return the start instead of the last iterate
    /// Accept the iterate reached after maxIterations without convergence
    /// (SOFA's NewtonRaphsonSolver with updateStateWhenDiverged; with
    /// maxIterations = 1 a backward-Euler step is SOFA's one linearisation).
    bool acceptAtIterationLimit = false;
    /// Chord steps with the last factor while the Newton decrement falls by
    /// at least this factor per iteration (0: off, every iteration factorises).
    double reuseFactorization = 0;
    /// A physical stopping rule (0: off): converged when the Newton decrement
    /// g.H^-1 g estimated with the factor in hand (J) is at most this ...
    double decrementTolerance = 0;
    /// ... and every component of that estimated correction -H^-1 g is at
    /// most this (m for positions, rad for rotations; 0: no such condition).
    double correctionTolerance = 0;
};

struct NewtonReport {
    bool converged = false;
    int iterations = 0;
    int linearSolves = 0;
    int regularizedSteps = 0;
    int chordSteps = 0;           ///< iterations that reused the last factorisation
    bool acceptedAtLimit = false; ///< converged only by acceptAtIterationLimit
    bool invalidStart = false;    ///< failed because the objective is infinite at the start
    double initialResidual = 0;
    double finalResidual = 0;
    std::string failure; ///< empty when converged
};

class NewtonMinimizer {
public:
    NewtonMinimizer(const MechanicalSystem& system, LinearSolver& linearSolver)
        : system_(system)
        , linearSolver_(linearSolver) {}

    /// Minimises from q (updated in place: the last accepted iterate).
    /// `startValue`, if given, is the objective at q, so it is not evaluated
    /// again (q must already satisfy the constraints); `startGradient`, if
    /// also given, is the objective's gradient there (used when the solve
    /// starts with the old factor, which needs no Hessian).
    NewtonReport minimize(Objective& objective, Configuration& q, const NewtonSettings& settings,
                          const double* startValue = nullptr, const DofVector* startGradient = nullptr);

    /// Assembles and factorises the objective's Hessian at q (with the
    /// constraints' map curvature at the last solve's gradient), for solves
    /// with the step matrix after a converged minimize (Lagrangian
    /// constraint corrections). A later minimize may start from this factor.
    LinearSolver::Status factorizeAt(Objective& objective, const Configuration& q);
    /// x = H^-1 b with the current factor (b and x on the reduced DOFs).
    LinearSolver::Status solveWithFactor(const DofVector& b, DofVector& x);

    /// |g| at the start and after each iteration of the last minimize call.
    const std::vector<double>& residualHistory() const { return residualHistory_; }

private:
    enum class StepResult { Accepted, Rejected, Failed, AtRoundoff, RegularizedAtRoundoff };

    /// Per-solve state: the assembler's layout, constraints enforced on q,
    /// the history cleared, the start kept if a failure restores it.
    void prepare(Configuration& q, const NewtonSettings& settings);
    /// The Newton iterations from q, whose objective is `value` and whose
    /// reduced gradient (norm `residual`) is in gradient_; `reuse`: the
    /// first step is tried with the previous solve's factor.
    NewtonReport iterate(Objective& objective, Configuration& q, double value, double residual, bool reuse,
                         const NewtonSettings& settings, NewtonReport& report);
    /// Completes `report` as a failure for `why` (restoring the start if asked).
    NewtonReport fail(NewtonReport& report, Objective& objective, Configuration& q, const NewtonSettings& settings,
                      const std::string& why);
    /// Completes `report` as converged at q and records the reactions.
    NewtonReport succeed(NewtonReport& report, const Configuration& q);

    /// Assembles H at q and tries steps with growing regularisation mu until one is accepted.
    StepResult regularizedStep(Objective& objective, Configuration& q, double& value, double& mu,
                               const NewtonSettings& settings, NewtonReport& report);
    /// Tries one regularised Newton step at q; on success q holds the new iterate.
    StepResult tryStep(Objective& objective, Configuration& q, double& value, double mu, const NewtonSettings& settings,
                       NewtonReport& report);
    /// A chord step from q along -H_old^-1 g (chordStep_, solved by
    /// decrementBelowRoundoff), full length only; Rejected if it does not
    /// decrease the energy enough.
    StepResult chordStep(Objective& objective, Configuration& q, double& value, const NewtonSettings& settings);
    bool converged(double residual, double previous, const NewtonSettings& settings, const NewtonReport& report) const;
    double freeNorm(const DofVector& v) const;
    /// Whether the Newton decrement at q, estimated with the factor of the
    /// last step's Hessian, is below the round-off of the energy `value`
    /// (or below the physical tolerances, when they are set).
    bool decrementBelowRoundoff(double value);
    /// fullGradient_ and gradient_ (reduced) at the solve's start, with H
    /// assembled in the same pass unless `reuse` (the old factor is tried
    /// first); returns |gradient_|.
    double startGradient(Objective& objective, const Configuration& q, bool reuse, const DofVector* given);
    /// The objective at q, with fullGradient_ and H assembled in the same
    /// pass (Objective::valueGradientAndHessian).
    double startWithHessian(Objective& objective, const Configuration& q);
    /// gradient_ = P^T fullGradient_; returns its norm over the free DOFs.
    double reducedStartGradient(const Configuration& q);
    /// Whether the linear solver still holds this minimiser's last factor,
    /// unregularised, for the current unknowns.
    bool factorReusable() const;
    /// chordStep_ = -H_old^-1 g and decrement_ = g.H_old^-1 g with the
    /// current factor; false if the solve fails or the decrement is negative.
    bool solveChord();
    /// fullGradient_ and its reduction gradient_ at the iterate the line
    /// search just accepted, from the gradient it evaluated there
    /// (trialFullGradient_); returns |gradient_|.
    double acceptedGradient(const Configuration& q);
    /// Whether the reduced gradient at trial_ (from trialFullGradient_) is
    /// smaller than at q: the acceptance of a trial whose energy change is
    /// within round-off.
    bool trialResidualFalls();
    /// True when |dx| is below what q can resolve in floating point.
    bool atRoundoff(const DofVector& dx, const Configuration& q) const;
    std::string failureReport(Objective& objective, const Configuration& q, const std::string& why);

    const MechanicalSystem& system_;
    LinearSolver& linearSolver_;
    SparseAssembler hessian_;
    std::vector<double> hessianValues_; ///< the unregularised values, to retry with another mu
    DofVector fullGradient_;            ///< dF/dq with the slave entries: the constraint forces at a solution
    DofVector trialFullGradient_;       ///< dF/dq at the line search's last trial
    DofVector gradient_, step_, rhs_, diagonal_, shift_, trialGradient_, travelled_;
    Configuration trial_, start_;
    Configuration invalidTrial_;      ///< the last trial the model rejected (infinite energy)
    bool sawInvalidTrial_ = false;    ///< in the current iteration
    bool lastStepFullNewton_ = false; ///< the last accepted step: alpha = 1, mu = 0
    bool hessianAssembled_ = false;   ///< H at q is in hessian_ (but for the map stiffness and finish)
    double stepDecrement_ = 0;        ///< the Newton decrement -g.dx at the start of the last accepted step
    double decrement_ = -1;           ///< the decrement at q with the last factor (< 0: none)
    DofVector chordStep_;             ///< -H_old^-1 g at q, from solveChord
    double reuseRatio_ = 0;           ///< settings.reuseFactorization of this solve
    double decrementTolerance_ = 0;   ///< settings.decrementTolerance of this solve
    double correctionTolerance_ = 0;  ///< settings.correctionTolerance of this solve
    bool lastStepChord_ = false;      ///< the last accepted step was a chord step
    // The linear solver's factor: ours while its count is unchanged.
    int factorCount_ = -1;
    int factorSize_ = -1;
    std::uint64_t factorMapVersion_ = 0;
    bool factorUnregularized_ = false;
    std::vector<double> residualHistory_; ///< reused between calls: no allocation per step
};

} // namespace flexgraph
