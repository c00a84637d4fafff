#pragma once
/// A constraint correction gives the compliance C of one system for SOFA's
/// Lagrangian route (ConstraintProblem.h): the position change
/// dq = C f that a generalised force f causes within the step, with the
/// free motion's other forces held. For a backward-Euler step C is the
/// inverse of the step's matrix A = M/h^2 + C_d/h + K (LinearSolver...),
/// or a diagonal approximation of it (Uncoupled...). The loop builds
/// W = H C H^T from it, and after the solve corrects the free motion by
/// dq = C H^T lambda, and the velocities by velocityFactor(h) dq.
///
/// A correction sits in the node of its system's ODE solver or below, as in
/// SOFA, and acts on that whole system, or (coveredState) on one of its
/// independent states: SOFA's uncoupled corrections, one per rigid body
/// under a shared solver.

#include "framework/core/Component.h"
#include "framework/mechanics/MechanicalSystem.h"

namespace flexgraph {

class ConstraintCorrection : public Component {
public:
    /// Prepares C for a step of h (s) whose free motion ended at qFree.
    /// Throws SceneError when it cannot (a matrix that is not positive definite).
    virtual void prepare(MechanicalSystem& system, const Configuration& qFree, double h) = 0;
    /// dq += C f for a generalised force f on the system's DOFs (N, N m),
    /// zero on its fixed DOFs; dq in m (rad). A per-state correction adds
    /// on its state's DOFs only.
    virtual void addCompliance(const DofVector& f, DofVector& dq) = 0;
    /// The state whose DOFs this correction alone covers; nullptr: the whole system.
    virtual const MechanicalState* coveredState() const { return nullptr; }
    /// The velocity change per unit position change: 1/h for a step of h.
    virtual double velocityFactor(double h) const { return 1.0 / h; }
    /// Added to W's diagonal on this system's rows (m/N): SOFA's regularizationTerm.
    virtual double regularization() const { return 0; }

    void compileInto(SystemBuilder& builder) override;
};

} // namespace flexgraph
