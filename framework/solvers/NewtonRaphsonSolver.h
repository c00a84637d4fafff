#pragma once
/// NewtonRaphsonSolver: the settings of the Newton loop used by StaticSolver
/// and EulerImplicitSolver (SOFA v24.12's component of the same name). The
/// algorithm is NewtonMinimizer's: a line search on the energy and automatic
/// regularisation, which SOFA's residual-based loop lacks.

#include "framework/core/Component.h"
#include "framework/solvers/NewtonMinimizer.h"

namespace flexgraph {

class NewtonRaphsonSolver final : public Component {
public:
    Data<unsigned> d_maxIterations{this, "maxNbIterationsNewton", 50,
                                   "maximum Newton iterations per solve (SOFA's default is 1)",
                                   rules::positive<unsigned>()};
    Data<double> d_absoluteResidual{this, "absoluteResidualStoppingThreshold", 1e-10,
                                    "stop when |residual| (N) falls below this (SOFA: 1e-5)",
                                    rules::nonNegative<double>()};
    Data<double> d_relativeInitial{this, "relativeInitialStoppingThreshold", 1e-9,
                                   "stop when |residual| / |initial residual| falls below this (SOFA: 1e-5)",
                                   rules::nonNegative<double>()};
    Data<double> d_relativeSuccessive{this, "relativeSuccessiveStoppingThreshold", 0.0,
                                      "stop when |residual| / |previous residual| falls below this; 0 is off "
                                      "(SOFA: 1e-5)",
                                      rules::nonNegative<double>()};
    Data<double> d_absoluteEstimateDifference{this, "absoluteEstimateDifferenceThreshold", 0.0,
                                              "stop when the Newton correction |dx| falls below this; 0 is off",
                                              rules::nonNegative<double>()};
    Data<double> d_relativeEstimateDifference{
        this, "relativeEstimateDifferenceThreshold", 0.0,
        "stop when |dx| / |displacement since the solve began| falls below this; 0 is off "
        "(SOFA divides by |x|, which depends on where the origin is)",
        rules::nonNegative<double>()};
    Data<unsigned> d_maxLineSearch{this, "maxNbIterationsLineSearch", 12,
                                   "maximum step reductions per line search (SOFA: 5)", rules::positive<unsigned>()};
    Data<double> d_lineSearchCoefficient{this, "lineSearchCoefficient", 0.5,
                                         "step reduction factor between line-search trials",
                                         rules::inRange(0.01, 0.99)};
    Data<double> d_armijo{this, "armijoCoefficient", 1e-4,
                          "sufficient decrease of the energy required by the line search (flexgraph)",
                          rules::inRange(0.0, 0.5)};
    Data<bool> d_regularize{this, "regularize", true,
                            "add a Levenberg-Marquardt shift when the step is not a descent (flexgraph)"};
    Data<double> d_reuseFactorization{
        this, "reuseFactorization", 0.0,
        "0 is off; rho > 0: an iteration reuses the last factorisation (a chord step, no assembly) while the "
        "last iteration shrank the Newton decrement by at least rho; same stopping tests (flexgraph)",
        rules::inRange(0.0, 0.5)};
    Data<double> d_decrementTolerance{
        this, "newtonDecrementThreshold", 0.0,
        "0 is off; > 0: also stop when the Newton decrement g.H^-1 g (J) estimated with the factor in hand "
        "after an iteration that validated it is at most this, and the estimated correction is within "
        "estimateCorrectionThreshold (flexgraph)",
        rules::nonNegative<double>()};
    Data<double> d_correctionTolerance{
        this, "estimateCorrectionThreshold", 0.0,
        "with newtonDecrementThreshold: the largest component of the estimated remaining correction "
        "-H^-1 g allowed (m for positions, rad for rotations); 0: no condition (flexgraph)",
        rules::nonNegative<double>()};
    Data<bool> d_updateStateWhenDiverged{this, "updateStateWhenDiverged", true,
                                         "on failure keep the last iterate (true) or the start (false)"};
    Data<bool> d_acceptAtIterationLimit{
        this, "acceptAtIterationLimit", false,
        "accept the last iterate when maxNbIterationsNewton is reached unconverged, as SOFA does with "
        "updateStateWhenDiverged (maxNbIterationsNewton=1: SOFA's one linearisation per step); off, such a "
        "solve is an error (flexgraph)"};
    Data<bool> d_warnWhenLineSearchFails{this, "warnWhenLineSearchFails", true,
                                         "print a warning when a line search fails and the step is regularised"};
    Data<bool> d_warnWhenDiverge{this, "warnWhenDiverge", true,
                                 "print a warning when the solve does not converge (it is an error either way)"};

    NewtonSettings settings() const;
};

} // namespace flexgraph
