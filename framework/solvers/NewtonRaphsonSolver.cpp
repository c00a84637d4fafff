#include "framework/solvers/NewtonRaphsonSolver.h"

#include "framework/core/ObjectFactory.h"

namespace flexgraph {

NewtonSettings NewtonRaphsonSolver::settings() const {
    NewtonSettings s;
    s.maxIterations = static_cast<int>(d_maxIterations.value());
    s.absoluteResidual = d_absoluteResidual.value();
    s.relativeInitialResidual = d_relativeInitial.value();
    s.relativeSuccessiveResidual = d_relativeSuccessive.value();
    s.absoluteCorrection = d_absoluteEstimateDifference.value();
    s.relativeCorrection = d_relativeEstimateDifference.value();
    s.maxLineSearchIterations = static_cast<int>(d_maxLineSearch.value());
    s.lineSearchShrink = d_lineSearchCoefficient.value();
    s.armijoCoefficient = d_armijo.value();
    s.regularize = d_regularize.value();
    s.restoreOnFailure = !d_updateStateWhenDiverged.value();
    s.acceptAtIterationLimit = d_acceptAtIterationLimit.value();
    s.reuseFactorization = d_reuseFactorization.value();
    s.decrementTolerance = d_decrementTolerance.value();
    s.correctionTolerance = d_correctionTolerance.value();
    return s;
}

namespace {
const bool registered = registerComponent<NewtonRaphsonSolver>(
    {.tag = "NewtonRaphsonSolver",
     .description = "Settings of the Newton loop (line search on the energy, regularisation) used by "
                    "StaticSolver and EulerImplicitSolver"});
} // namespace

} // namespace flexgraph
