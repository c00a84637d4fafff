#pragma once
/// A function that a Newton solve minimises over configurations: the total
/// potential energy for statics, the incremental potential for a backward
/// Euler step. Gradients are in DOF space (see StateTypes.h).

#include <cmath>
#include <string>

#include "framework/linalg/SparseAssembler.h"
#include "framework/mechanics/Configuration.h"

namespace flexgraph {

class Objective {
public:
    virtual ~Objective() = default;
    virtual double value(const Configuration& q) = 0;
    /// g = dF/dq (the negative residual force), fixed DOFs included (the solver zeroes them).
    virtual void gradient(const Configuration& q, DofVector& g) = 0;
    /// value(q) and, when it is finite, gradient(q, g), in one evaluation
    /// where the objective can share the work.
    virtual double valueAndGradient(const Configuration& q, DofVector& g) {
        const double v = value(q);
        if (std::isfinite(v))
            gradient(q, g);
        return v;
    }
    /// Assembles the Hessian (or a positive approximation of it) into H, between begin and finish.
    virtual void hessian(const Configuration& q, SparseAssembler& H) = 0;
    /// gradient(q, g) and hessian(q, H) in one evaluation where the
    /// objective can share the work.
    virtual void gradientAndHessian(const Configuration& q, DofVector& g, SparseAssembler& H) {
        gradient(q, g);
        hessian(q, H);
    }
    /// value(q) and, when it is finite, gradientAndHessian(q, g, H), in one
    /// evaluation where the objective can share the work (a Newton start).
    virtual double valueGradientAndHessian(const Configuration& q, DofVector& g, SparseAssembler& H) {
        const double v = value(q);
        if (std::isfinite(v))
            gradientAndHessian(q, g, H);
        return v;
    }
    /// Which terms make up the residual at one DOF, for failure reports.
    virtual std::string explainResidual(const Configuration& q, int dof) = 0;
};

} // namespace flexgraph
