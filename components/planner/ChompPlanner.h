#pragma once
/// ChompPlanner: CHOMP's covariant gradient descent (Ratliff et al. 2009,
/// Zucker et al. 2013) on the hands' waypoints, with the deformation energy
/// of the scene's own object model in the cost: the paper's Eq. (1),
///
///   U(xi) = w_s F_smooth(xi) + w_e sum_k Pi*(x_k)                       (J)
///
/// xi = the N interior waypoint positions of every hand, at times
/// t_k = t_0 + k dt (k = 1..N, dt = (t_end - t_0) / (N + 1)); the start and
/// end poses (k = 0, N + 1) are fixed, and orientations follow the initial
/// trajectory. The terms:
///   F_smooth = 1/(2 dt) sum_k |x_k+1 - x_k|^2   (the integral of |v|^2 / 2, m^2/s)
///   E*(x_k)   the internal energy (elastic, obstacle penalty: the paper's
///             F_energy and F_obs, with the scene's contact stiffness) of the
///             scene at its static equilibrium q*(x_k), the hands' references
///             at waypoint k, solved by Newton from the equilibrium of waypoint
///             k - 1 (quasi-static continuation, friction anchored there).
///             External loads (gravity) shape q* but are not a cost: otherwise
///             the plan would lower the object to gain potential energy.
/// Gradient: F_smooth is quadratic, (w_s/dt) (A0 xi + b) with A0 = tridiag(-1 2 -1).
/// With Pi = E - f_ext . q the total potential, E* = Pi* + f_ext . q*: by the
/// envelope theorem dPi*/dx_ref = -f, f = K (x - x_ref) the hand's feedback
/// force at equilibrium (Eq. (2)), and dq*/dx_ref = H^-1 S^T K (H the
/// reduced Hessian at q*, S the hand's DOFs), so
///   dE*/dx_ref = -f + K S H^-1 f_ext     (one extra solve per waypoint). The covariant step is
///   d = -M^-1 grad U,  M = (w_s/dt) A0  (per coordinate),
/// applied with a banded (tridiagonal) factorisation, optionally bounded so
/// that no waypoint moves more than `maxStep` (CHOMP's step-size bound in the
/// workspace), and scaled by a backtracking line search on U (Armijo). With
/// w_e = 0 one full step reaches the smoothness optimum: evenly spaced points
/// on the segment. The gradient holds the friction anchors fixed: it is exact
/// without friction (tested); with it, U also depends on the earlier
/// waypoints through the anchors, which the gradient does not see.
/// The end pose's equilibrium E*(x_N+1), reached from waypoint N's, is part of
/// U (w_e E*(x_N+1)): without it U is lowest for paths that keep the object
/// away from the obstacle until the last interval and drop it there. The end
/// pose is fixed, so its gradient term is zero with the anchors held fixed.
/// `criteria` (e.g. a RingPlacementCriterion) are judged on the equilibrium
/// at the end pose after the initial and the planned path and recorded in the
/// report: the planner's own prediction of the outcome. With keepCriteria the
/// line search accepts a step only if the trial's end equilibrium still meets
/// every criterion (feasibility-preserving descent from a start that meets
/// them, e.g. a user's coarse sketch): U is then minimised over the paths
/// that the model predicts to succeed. Converged: the metric gradient norm
/// below `tolerance`, or an accepted step lowering U by less than
/// relativeTolerance |U|, or (stepTolerance > 0) when no step moving a
/// waypoint by stepTolerance or more lowers U: with friction the gradient
/// holds the anchors fixed and so is inexact, and the descent ends where it
/// no longer predicts U; or (keepCriteria) at the criteria's boundary: the
/// covariant step lowers U but leaves the criteria at every trial length,
/// down to the step floor (the report's "convergence" says
/// which; the boundary is a constrained stop along CHOMP's direction, not a
/// projected-gradient optimum).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>

#include "components/controller/HandController.h"
#include "components/planner/Planner.h"
#include "framework/core/MultiLink.h"
#include "framework/io/ResultReporter.h"
#include "framework/mechanics/MechanicalSystem.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/solvers/NewtonMinimizer.h"
#include "framework/solvers/Objectives.h"

namespace flexgraph {

namespace chomp {

/// Rows: interior waypoints k = 1..N; columns: x y z of hand 0, hand 1, ...
using Waypoints = Eigen::MatrixXd;

/// The smoothness metric M = (w/dt) A0 on N waypoints, factorised once.
class SmoothnessMetric {
public:
    void build(int n, double dt, double weight) {
        scale_ = weight / dt;
        SparseMatrix a(n, n);
        std::vector<Eigen::Triplet<double>> t;
        for (int k = 0; k < n; ++k) {
            t.emplace_back(k, k, 2 * scale_);
            if (k + 1 < n)
                t.emplace_back(k + 1, k, -scale_);
        }
        a.setFromTriplets(t.begin(), t.end());
        factor_.compute(a); // natural ordering: a tridiagonal LDL^T, no fill
    }
    /// w_s F_smooth of the whole path (J).
    double cost(const Eigen::RowVectorXd& start, const Waypoints& x, const Eigen::RowVectorXd& end) const {
        double sum = (x.row(0) - start).squaredNorm() + (end - x.row(x.rows() - 1)).squaredNorm();
        for (Index k = 0; k + 1 < x.rows(); ++k)
            sum += (x.row(k + 1) - x.row(k)).squaredNorm();
        return 0.5 * scale_ * sum;
    }
    /// Adds its gradient M x + b to g.
    void addGradient(const Eigen::RowVectorXd& start, const Waypoints& x, const Eigen::RowVectorXd& end,
                     Waypoints& g) const {
        const Index n = x.rows();
        for (Index k = 0; k < n; ++k) {
            const Eigen::RowVectorXd previous = k == 0 ? start : Eigen::RowVectorXd(x.row(k - 1));
            const Eigen::RowVectorXd next = k + 1 == n ? end : Eigen::RowVectorXd(x.row(k + 1));
            g.row(k) += scale_ * (2 * x.row(k) - previous - next);
        }
    }
    /// M^-1 g.
    Waypoints solve(const Waypoints& g) const { return factor_.solve(g); }
    /// g^T M^-1 g: the squared gradient norm in the metric.
    double dualNorm2(const Waypoints& g) const { return (g.array() * solve(g).array()).sum(); }

private:
    double scale_ = 0;
    Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> factor_;
};

/// The cost at one iterate, with its parts.
struct Evaluation {
    double cost = std::numeric_limits<double>::infinity();
    double smoothness = 0;
    double energy = 0;                 ///< w_e sum_k E*(x_k)
    double finalEnergy = 0;            ///< E* at the end pose, after the path (J); w_e times it is in cost
    std::vector<Configuration> states; ///< the equilibria at t_0 .. t_N+1, in path order
    int newtonIterations = 0;
    Waypoints gradient;
    std::string failure; ///< the waypoint whose static solve failed, if any
    bool ok() const { return failure.empty(); }
};

} // namespace chomp

class ChompPlanner final : public Planner {
public:
    MultiLink<HandController> l_hands{this, "hands",
                                      "the hands to plan for (their HandControllers); each "
                                      "follows its Trajectory, which gives the initial path",
                                      "HandController"};
    Link<LinearSolver> l_linearSolver{this, "linearSolver",
                                      "linear solver of the static solves; default: the one in this node or "
                                      "an ancestor",
                                      "LinearSolver"};
    Data<unsigned> d_waypoints{this, "nbWaypoints", 20, "N: interior waypoints per hand (>= 1)",
                               rules::positive<unsigned>()};
    Data<double> d_startTime{this, "startTime", 0.0, "t_0 (s): the fixed start pose is the path's pose at t_0"};
    Data<double> d_endTime{this, "endTime", -1.0,
                           "t_end (s): the fixed end pose; default (< 0): the first hand's last keyframe time"};
    Data<double> d_smoothnessWeight{this, "smoothnessWeight", 1.0,
                                    "w_s (J s/m^2): weight of F_smooth = 1/(2 dt) sum |x_k+1 - x_k|^2",
                                    rules::positive<double>()};
    Data<double> d_energyWeight{this, "energyWeight", 1.0,
                                "w_e (1): weight of the equilibrium potential energy summed over waypoints",
                                rules::nonNegative<double>()};
    Data<unsigned> d_iterations{this, "iterations", 100, "maximum CHOMP iterations", rules::positive<unsigned>()};
    Data<double> d_tolerance{this, "tolerance", 1e-9,
                             "converged when the metric norm of the gradient, sqrt(g^T M^-1 g), is below this "
                             "(sqrt(J))",
                             rules::positive<double>()};
    Data<double> d_relativeTolerance{this, "relativeTolerance", 1e-9,
                                     "converged when an accepted step lowers U by less than this times |U| (1)",
                                     rules::positive<double>()};
    Data<double> d_stepTolerance{this, "stepTolerance", 0.0,
                                 "converged when no step with a largest waypoint move of at least this (m) "
                                 "lowers U (the line search's floor; an x tolerance); 0: the floor is 1 um and "
                                 "reaching it is a failure",
                                 rules::nonNegative<double>()};
    Data<bool> d_keepCriteria{this, "keepCriteria", false,
                              "accept a step only if the end equilibrium still meets every criterion (needs "
                              "criteria, and an initial path that meets them)"};
    Data<double> d_residualTolerance{this, "residualTolerance", 1e-6,
                                     "static solves: |residual| (N) at which Newton stops; above the "
                                     "round-off of stiff hand springs (HandController.h)",
                                     rules::positive<double>()};
    Data<unsigned> d_newtonIterations{this, "newtonIterations", 50, "static solves: maximum Newton iterations",
                                      rules::positive<unsigned>()};
    Data<double> d_maxStep{this, "maxStep", 0.0,
                           "largest waypoint move (m) of a step's first trial: the covariant step is scaled "
                           "down to it before the line search (0: no bound, the full step first)",
                           rules::nonNegative<double>()};
    MultiLink<ResultReporter> l_criteria{this, "criteria",
                                         "success criteria (e.g. RingPlacementCriterion) judged on the "
                                         "equilibrium at the end pose after the initial and the planned path; "
                                         "recorded in the report; a plan that fails them is not written "
                                         "(with keepCriteria they also bound the line search)",
                                         "ResultReporter"};

    void init(InitContext& ctx) override;

    PlanResult plan(CompiledScene& scene) override;

    // The steps of plan(), public for tests.

    /// Prepares the static solves, the waypoint times and the metric.
    void setUp(CompiledScene& scene);
    /// The initial path's positions at the interior waypoint times.
    chomp::Waypoints initialWaypoints() const;
    /// U and its gradient at waypoints x (quasi-static solves along the path).
    chomp::Evaluation evaluate(const chomp::Waypoints& x);
    /// Restores the scene's trajectories and states.
    void tearDown();
    const chomp::SmoothnessMetric& metric() const { return metric_; }

private:
    MechanicalSystem& systemOfHands(CompiledScene& scene) const;
    double solveWaypoint(double t, Configuration& q, chomp::Evaluation& e);
    /// Adds w_e dE*/dx_ref of waypoint k (row k - 1) at the equilibrium q.
    void addEnergyGradient(std::size_t k, const Configuration& q, chomp::Evaluation& e);
    std::vector<Keyframes> keyframes(const chomp::Waypoints& x) const;
    void useKeyframes(const std::vector<Keyframes>& k) const;
    nlohmann::json iterationRecord(int iteration, const chomp::Evaluation& e, double step, double alpha) const;
    /// The criteria's results at the end equilibrium of e (publishes it).
    nlohmann::json outcome(const chomp::Evaluation& e) const;
    /// Whether every criterion judges the end equilibrium of e a success (publishes it).
    bool meetsCriteria(const chomp::Evaluation& e) const;
    void recordOutcomes(nlohmann::json& report, const nlohmann::json& initial, const chomp::Evaluation& e) const;
    /// One line search along the covariant step from x; returns its step length, 0 if none decreased U
    /// (with keepCriteria: and met the criteria), down to the step floor. atBoundary: its shortest trial lowered
    /// U but failed them.
    double lineSearch(const chomp::Waypoints& x, const chomp::Waypoints& direction, double slope, double alpha,
                      const chomp::Evaluation& current, chomp::Evaluation& trial, bool& atBoundary);

    /// CHOMP's iterations from x and its evaluation (both updated); returns the last step fraction.
    double descend(chomp::Waypoints& x, chomp::Evaluation& current, PlanResult& result, nlohmann::json& history);
    void noStep(int iteration, bool atBoundary, double slope, PlanResult& result) const;

    LinearSolver* linearSolver_ = nullptr;
    double endTime_ = 0;

    // Set up by plan().
    MechanicalSystem* system_ = nullptr;
    std::unique_ptr<NewtonMinimizer> newton_;
    std::unique_ptr<StaticObjective> objective_;
    SparseAssembler hessian_;
    DofVector loads_, internal_, gradient_, response_;
    NewtonSettings settings_;
    Configuration q0_;
    DofVector v0_;
    std::vector<double> times_; ///< t_0 .. t_N+1
    double dt_ = 0;
    Eigen::RowVectorXd start_, end_;
    std::vector<Keyframes> initial_; ///< each hand's keyframes as the scene gave them
    chomp::SmoothnessMetric metric_;
};

} // namespace flexgraph
