#pragma once
/// The finite-difference harness every force field must pass (SOFA's
/// ForceField test, Drake's constitutive-model checks): at a configuration q,
///   force      f = -dE/dq         against central differences of energy()
///   combined   energyAndForce(), addForceAndStiffness(), energyForceAndStiffness()
///              equal to the separate calls
///   stiffness  K =  d2E/dq2       against central differences of addForce()
/// and K is symmetric. Differences are taken along the DOF increments of
/// StateTypes.h (world-frame rotation vectors on rigid frames). On rotations
/// the derivative of the force is not symmetric away from equilibrium (it has
/// a skew part -[f]x / 2); K is compared with its symmetric part, which is the
/// Hessian of the energy along the retraction.

#include <random>
#include <string>

#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalSystem.h"

namespace flexgraph::testing {

struct CheckOptions {
    double step = 1e-6;          ///< finite-difference step (m, rad)
    double tolerance = 1e-6;     ///< relative error allowed
    double absoluteFloor = 1e-9; ///< errors below this (in N or N/m) always pass
};

struct DerivativeCheck {
    double forceError = 0;     ///< max |f - f_fd| / max(|f|, floor)
    double stiffnessError = 0; ///< max |K - K_fd| / max(|K|, floor)
    double symmetryError = 0;  ///< max |K - K^T| / max(|K|, floor)
    double combinedError = 0;  ///< the one-pass calls (energyAndForce, ...) against the separate ones, relative
    std::string worst;         ///< where the largest error is
    bool passed = false;
};

/// Checks one force field at q; the system gives the DOF layout.
DerivativeCheck checkForceField(const ForceField& forceField, const MechanicalSystem& system, const Configuration& q,
                                const CheckOptions& options = {});

/// q moved by a random increment of size up to `amplitude` per DOF (m, rad),
/// reproducibly from `seed`; fixed DOFs are moved too.
Configuration perturbed(const MechanicalSystem& system, const Configuration& q, double amplitude, unsigned seed);

} // namespace flexgraph::testing
