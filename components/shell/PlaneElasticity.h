#pragma once
/// Isotropic linear elasticity of a thin sheet in its own plane: the Lame pair
/// (mu, lambda*) acting on a 2 x 2 strain eps, sigma = 2 mu eps + lambda* tr(eps) I.
///
/// Plane stress (a membrane, sigma_33 = 0): lambda* = 2 mu lambda / (lambda + 2 mu)
/// = E nu / (1 - nu^2), so that sigma = E / (1 - nu^2) [[1, nu, 0], [nu, 1, 0],
/// [0, 0, (1 - nu)/2]] in Voigt form (engineering shear), SOFA's plane-stress
/// matrix. Plane strain (eps_33 = 0): lambda* = lambda = E nu / ((1 + nu)
/// (1 - 2 nu)), SOFA's E / ((1 + nu)(1 - 2 nu)) [[1 - nu, nu, 0], [nu, 1 - nu, 0],
/// [0, 0, 1/2 - nu]]. Both have mu = E / (2 (1 + nu)). Units: Pa, or N/m when
/// the sheet's thickness is folded into E (SOFA's TriangularFEMForceField).

#include <string>

#include <Eigen/Core>

#include "framework/core/Error.h"
#include "framework/core/Text.h"

namespace flexgraph::shell {

using Mat2 = Eigen::Matrix2d;

struct PlaneElasticity {
    double mu = 0;     ///< shear modulus (Pa)
    double lambda = 0; ///< lambda* of plane stress, lambda of plane strain (Pa)

    /// sigma(eps) = 2 mu eps + lambda tr(eps) I.
    Mat2 stress(const Mat2& strain) const { return 2 * mu * strain + lambda * strain.trace() * Mat2::Identity(); }
    /// W(eps) = mu |eps|^2 + lambda/2 tr^2(eps) (J/m^3): sigma is its gradient.
    double energy(const Mat2& strain) const {
        const double t = strain.trace();
        return mu * strain.squaredNorm() + 0.5 * lambda * t * t;
    }

    /// From Young's modulus E > 0 and Poisson's ratio nu: in (-1, 1/2] for plane
    /// stress (1/2: an incompressible sheet, lambda* = 2 mu stays finite), in
    /// (-1, 1/2) for plane strain. Throws ComponentError naming `where` otherwise.
    static PlaneElasticity fromYoungPoisson(double young, double poisson, bool planeStrain,
                                            const std::string& where = {}) {
        const std::string at = where.empty() ? "" : " (" + where + ")";
        if (!(young > 0))
            throw ComponentError("youngModulus" + at + " must be > 0, not " + text::formatDouble(young));
        const bool inRange = poisson > -1 && (planeStrain ? poisson < 0.5 : poisson <= 0.5);
        if (!inRange)
            throw ComponentError("poissonRatio" + at + " must be in " + (planeStrain ? "(-1, 0.5)" : "(-1, 0.5]") +
                                 (planeStrain ? " for plane strain" : " for plane stress") + ", not " +
                                 text::formatDouble(poisson));
        PlaneElasticity e;
        e.mu = young / (2 * (1 + poisson));
        e.lambda = planeStrain ? young * poisson / ((1 + poisson) * (1 - 2 * poisson))
                               : young * poisson / (1 - poisson * poisson);
        return e;
    }
};

} // namespace flexgraph::shell
