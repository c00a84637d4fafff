#pragma once
/// A preconditioner: a linear solver whose solve applies a cheap, fixed
/// approximation M^-1 of A^-1 (Jacobi, block Jacobi, SSOR). It is meant to be
/// named by a PCGLinearSolver's `preconditioner` link; it cannot solve Newton
/// steps by itself (LinearSolverLookup refuses it as an ODE solver's linear
/// solver), since its solve is not A^-1 b.

#include "framework/solvers/LinearSolver.h"

namespace flexgraph {

class Preconditioner : public LinearSolver {
public:
    /// M is symmetric positive definite when factorize succeeded.
    bool needsPositiveDefinite() const override { return true; }
};

} // namespace flexgraph
