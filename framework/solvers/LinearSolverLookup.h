#pragma once
/// Which linear solver an ODE solver uses: the one its `linearSolver` link
/// names, else the one in its node or the nearest ancestor holding any, as
/// for every dependency (Node.h's findInContext), except that a solver that a
/// PCGLinearSolver of that node names as its preconditioner is not a
/// candidate: SOFA's scenes put the PCG and its preconditioner side by side
/// and let the ODE solver find the PCG. A Preconditioner (Jacobi, SSOR...)
/// cannot be the ODE solver's linear solver.

#include "framework/core/Link.h"
#include "framework/solvers/LinearSolver.h"

namespace flexgraph {

LinearSolver& resolveLinearSolver(InitContext& ctx, const Component& self, const Link<LinearSolver>& link);

} // namespace flexgraph
