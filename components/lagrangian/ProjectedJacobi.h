#pragma once
/// Projected block Jacobi on a ConstraintProblem, SOFA's
/// ImprovedJacobiConstraintSolver (after Francu and Moldoveanu, "An Improved
/// Jacobi Solver for Particle Simulation", VRPHYS 2014). Every iteration k
/// solves all the blocks' laws (BlockLaws.h) from the same residual, that of
/// the iteration's start, scaled by rho:
///
///   d_k = delta_free + W lambda_k                        (m)
///   lambda_(k+1) = law(rho d_k) + beta_k (lambda_k - lambda_(k-1))
///
/// rho = 1, or under useSpectralCorrection
///   rho = spectralCorrectionFactor min(1, 0.9 * 2 / spr(W))
/// with spr(W) W's spectral radius taken in its own units (m/N), as SOFA does:
/// the cap at 1 makes it a pure step factor unless spr(W) > 1.8 m/N.
/// The momentum beta_k = min(1, (k / maxIterations)^conjugateResidueSpeedFactor)
/// under useConjugateResidue, else 0; it is added after the projection, so an
/// iterate may leave the friction cone by beta times the last change (SOFA's
/// choice; the change vanishes at convergence).
///
/// Each iteration starts from lambda = 0 (SOFA's Jacobi takes no initial
/// guess). A block's error is sqrt(sum_(l in B) sum_j (W_lj dlambda_j)^2)
/// (m), dlambda the latest change of each multiplier: this iteration's for
/// the blocks visited so far, the last one's for the others, SOFA's measure
/// in SOFA's order. The iteration's error is their sum; it ends the solve when
/// below the tolerance (times the number of rows under scaleTolerance), from
/// the second iteration on, or, under allVerified, when every block's is
/// (each row's partial sum below the unscaled tolerance).

#include <vector>

#include <Eigen/Dense>

#include "components/lagrangian/BlockLaws.h"
#include "framework/lagrangian/ConstraintSolver.h"

namespace flexgraph {

struct JacobiSettings {
    int maxIterations = 1000;
    double tolerance = 1e-3;           ///< on an iteration's error (m)
    bool scaleTolerance = true;        ///< tolerance times the number of rows
    bool allVerified = false;          ///< every block's error below the tolerance
    double regularization = 0;         ///< added to W's diagonal (m/N) ...
    bool svdRegularization = false;    ///< ... or W's eigenvalues below it raised to it
    bool spectralCorrection = false;   ///< rho from W's spectral radius
    double spectralFactor = 1;         ///< its factor
    bool conjugateResidue = false;     ///< the momentum beta
    double conjugateResidueSpeed = 10; ///< beta's exponent
};

class ProjectedJacobi {
public:
    /// Solves `problem` from lambda = 0; its lambda holds the result.
    ConstraintSolveReport solve(ConstraintProblem& problem, const JacobiSettings& settings);

    /// rho for `settings` on W (1 without the spectral correction).
    static double stepFactor(const Eigen::MatrixXd& w, const JacobiSettings& settings);

private:
    /// One iteration's block solves; returns its error and sets verified_.
    double iterate(ConstraintProblem& problem, double rho, double beta, double tolerance);

    BlockLaws laws_;
    Eigen::VectorXd d_, corrected_, last_, change_;
    bool verified_ = false;
};

} // namespace flexgraph
