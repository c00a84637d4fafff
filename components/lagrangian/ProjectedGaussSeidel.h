#pragma once
/// Projected block Gauss-Seidel on a ConstraintProblem (SOFA's
/// BlockGaussSeidelConstraintSolver, its older GenericConstraintSolver and
/// the nonlinear Gauss-Seidel of LCPConstraintSolver): a sweep visits the
/// blocks in order, and solves each one's law with the others' multipliers
/// held, from the residual r = delta_free + W lambda:
///
///   Bilateral        lambda_B -= W_BB^-1 r_B
///   Unilateral       lambda = max(0, lambda - r / W_ii)
///   FrictionContact  the normal as Unilateral; then, if it pushes, the
///                    tangents lambda_t -= r_t / w (w the largest eigenvalue
///                    of W_tt), projected onto the disk |lambda_t| <= mu
///                    lambda_n (Coulomb's cone): at the fixed point a sliding
///                    contact's friction opposes its slip, as Coulomb's
///                    maximal dissipation asks (W_tt^-1 r_t would not)
///
/// each update relaxed by SOR's omega before its projection. A block's change
/// is sum_i W_ii |lambda_i - lambda_i,old| (m); a sweep's is the sum over the
/// blocks (SOFA's measure). The sweeps stop when it falls below the
/// tolerance, times the number of blocks under scaleTolerance, or, under
/// allVerified, when every block's change does. Blocks whose rows move
/// nothing (W_BB singular: both sides static) keep lambda = 0.
///
/// NNCG (Silcowitz, Niebe and Erleben 2010, SOFA's NNCGConstraintSolver)
/// accelerates the sweeps as nonlinear conjugate gradients: with the sweep's
/// step r_k = PGS(lambda_k) - lambda_k, beta = |r_k|^2 / |r_(k-1)|^2, the
/// iterate moves on by beta p_(k-1) and p_k = beta p_(k-1) + r_k, restarting
/// (p = 0) whenever beta > 1.
///
/// The same sweeps run on W formed or unbuilt (ComplianceOperator.h): the
/// unbuilt ones keep each system's motion dq_s = C_s H_s^T lambda current
/// after every update, O(m n) a sweep and n m memory instead of m^2.

#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "components/lagrangian/BlockLaws.h"
#include "components/lagrangian/ComplianceOperator.h"
#include "framework/lagrangian/ConstraintSolver.h"

namespace flexgraph {

struct GaussSeidelSettings {
    int maxIterations = 1000;
    double tolerance = 1e-3;        ///< on a sweep's change (m)
    double sor = 1;                 ///< relaxation omega in (0, 2)
    bool scaleTolerance = false;    ///< tolerance times the number of blocks
    bool allVerified = false;       ///< every block's change below the tolerance
    double regularization = 0;      ///< added to W's diagonal (m/N) ...
    bool svdRegularization = false; ///< ... or W's eigenvalues below it raised to it
    bool nonlinearCG = false;       ///< NNCG acceleration
    std::optional<double> mu;       ///< replaces every contact's friction coefficient (LCPConstraintSolver)
};

class ProjectedGaussSeidel {
public:
    ConstraintSolveReport solve(ConstraintProblem& problem, const GaussSeidelSettings& settings);

private:
    /// One sweep; returns its total change, and sets largestBlockChange_.
    double sweep(ConstraintProblem& problem, ComplianceOperator& w, const GaussSeidelSettings& settings);

    BlockLaws laws_;
    Eigen::VectorXd residual_, previous_, step_, direction_;
    double largestBlockChange_ = 0;
};

} // namespace flexgraph
