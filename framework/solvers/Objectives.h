#pragma once
/// The two objectives the ODE solvers minimise.
///
/// StaticObjective: the total potential energy Pi(q) = sum of force-field
/// energies, external loads scaled by a load factor.
///
/// IncrementalPotential: one backward Euler step from (q0, v0) over h is the
/// minimiser of
///     Phi(q) = 1/(2 h^2) |d - h v0|^2_M + 1/(2 h) |d|^2_C - d . f_in + Pi(q),
/// with d = q (-) q0 (rotation vectors on rigid frames), M the mass matrix and
/// C = alpha M + beta K + C_ff the damping (Rayleigh plus the force fields'
/// own viscosity), both frozen at q0, and f_in the gyroscopic force at (q0, v0).
/// Its stationarity condition is M (v1 - v0) / h = f(q1) - C v1 + f_in, with
/// v1 = d / h. The Hessian used is M/h^2 + C/h + K(q), exact for points and
/// exact to first order in the step's rotation for rigid frames.

#include "framework/mechanics/MechanicalSystem.h"
#include "framework/solvers/Objective.h"

namespace flexgraph {

/// "force at this DOF: /root/springs -12.3, /root/mass 9.81" for failure reports.
std::string explainForces(const MechanicalSystem& system, const Configuration& q, int dof, double loadFactor);

class StaticObjective final : public Objective {
public:
    explicit StaticObjective(const MechanicalSystem& system)
        : system_(system) {}
    void setLoadFactor(double lambda) { loadFactor_ = lambda; }

    double value(const Configuration& q) override;
    void gradient(const Configuration& q, DofVector& g) override;
    void hessian(const Configuration& q, SparseAssembler& H) override;
    std::string explainResidual(const Configuration& q, int dof) override;

private:
    const MechanicalSystem& system_;
    double loadFactor_ = 1.0;
};

class IncrementalPotential final : public Objective {
public:
    struct Damping {
        double rayleighMass = 0;      ///< alpha (1/s)
        double rayleighStiffness = 0; ///< beta (s)
    };

    explicit IncrementalPotential(const MechanicalSystem& system)
        : system_(system) {}

    /// The first-order scheme (SOFA's EulerImplicitSolver firstOrder): M q' =
    /// f(q), whose backward-Euler step minimises 1/(2h) |d|_M^2 + Pi(q). It is
    /// the second-order potential with M replaced by h M and v0 by 0, and no
    /// damping (SOFA's first-order system is M - h K, without Rayleigh terms).
    void setFirstOrder(bool firstOrder) { firstOrder_ = firstOrder; }

    /// Freezes the step's start, mass and damping matrices.
    void beginStep(const Configuration& q0, const DofVector& v0, double h, Damping damping);
    /// v1 = (q (-) q0) / h, zero on fixed DOFs.
    void velocity(const Configuration& q, DofVector& v);

    double value(const Configuration& q) override;
    void gradient(const Configuration& q, DofVector& g) override;
    double valueAndGradient(const Configuration& q, DofVector& g) override;
    void hessian(const Configuration& q, SparseAssembler& H) override;
    void gradientAndHessian(const Configuration& q, DofVector& g, SparseAssembler& H) override;
    double valueGradientAndHessian(const Configuration& q, DofVector& g, SparseAssembler& H) override;
    std::string explainResidual(const Configuration& q, int dof) override;

private:
    /// The step terms' gradient a_ (inertia, damping, gyroscopic force) from
    /// my_ and cd_, through the rotation Jacobians.
    void stepGradient();
    /// d = q (-) q0 and, for rigid frames, the Jacobians of d; then
    /// y = d - h v0, M y and C d.
    void updateDifference(const Configuration& q);
    /// 1/(2 h^2) y.My - d.f_in + 1/(2 h) d.Cd.
    double stepEnergy() const;
    /// Phi = the step terms + `potential`, and g = a_ - forces_ (the forces
    /// at q already in forces_); an infinite potential is returned as is.
    double addStepTerms(const Configuration& q, double potential, DofVector& g);
    /// H += M / h^2 + C / h.
    void addStepMatrix(SparseAssembler& H);
    /// C' = beta K(q0) + C_ff(q0), if beginStep left it to assemble.
    void assembleDampingMatrix();
    /// valueGradientAndHessian's pass at q = q0 with C' still to assemble:
    /// K(q0) goes to H and, scaled by beta, to C' (the Rayleigh damping and
    /// the first Hessian share their stiffness, as in SOFA's step). Returns
    /// the potential energy; the forces are in forces_.
    double linearizeAtStart(const Configuration& q, SparseAssembler& H);

    const MechanicalSystem& system_;
    Configuration q0_;
    DofVector v0_, inertialForce_;
    double h_ = 0;
    Damping damping_;
    SparseAssembler mass_, damping_matrix_; ///< M and C' = beta K + C_ff at q0 (C = alpha M + C')
    bool hasDampingMatrix_ = false;         ///< whether the step has a C'
    bool dampingPending_ = false;           ///< C' is still to assemble for this step
    double massScale_ = 0;                  ///< 1 / h^2 + alpha / h
    bool firstOrder_ = false;
    DofVector d_, y_, md_, my_, cd_, mv0_, product_, a_, forces_;
    std::vector<Mat3> jacobians_;
    std::vector<std::uint8_t> noneFixed_;
};

} // namespace flexgraph
