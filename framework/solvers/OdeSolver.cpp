#include "framework/solvers/OdeSolver.h"

namespace flexgraph {

std::string OdeSolver::factorizeStepMatrix(const Configuration&) {
    return "its integration scheme has no step matrix to solve with (an explicit scheme); use "
           "UncoupledConstraintCorrection, or an implicit solver";
}

bool OdeSolver::solveStepMatrix(const DofVector&, DofVector&) {
    return false;
}

} // namespace flexgraph
