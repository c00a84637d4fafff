#pragma once
/// Linear (small-strain) isotropic elasticity, SOFA's TetrahedronFEMForceField
/// method="small":
///   W = mu |eps|^2 + lambda/2 tr(eps)^2,  eps = sym(F - I)     (J/m^3)
///   P = 2 mu eps + lambda tr(eps) I                            (Pa)
///   dP/dF(iJ, kL) = mu (d_ik d_JL + d_iL d_Jk) + lambda d_iJ d_kL
/// with mu, lambda the Lame parameters (Pa). Defined for every F (no
/// inversion check: the linear model has none) and not invariant under
/// rotations: a rigid rotation by R gives eps = sym(R) - I != 0.

#include "components/fem/material/HyperelasticTensor.h"

namespace flexgraph::fem {

struct SmallStrainElastic {
    double mu = 0;     ///< shear modulus (Pa)
    double lambda = 0; ///< first Lame parameter (Pa)

    double energy(const Mat3& F) const {
        const Mat3 eps = strain(F);
        return mu * eps.squaredNorm() + 0.5 * lambda * eps.trace() * eps.trace();
    }
    Mat3 stress(const Mat3& F) const {
        const Mat3 eps = strain(F);
        return 2 * mu * eps + lambda * eps.trace() * Mat3::Identity();
    }
    /// Constant: independent of F.
    Mat9 tangent() const {
        Mat9 A = Mat9::Zero();
        for (int i = 0; i < 3; ++i)
            for (int J = 0; J < 3; ++J) {
                A(vecIndex(i, J), vecIndex(i, J)) += mu;
                A(vecIndex(i, J), vecIndex(J, i)) += mu;
                A(vecIndex(i, i), vecIndex(J, J)) += lambda;
            }
        return A;
    }

    static Mat3 strain(const Mat3& F) { return 0.5 * (F + F.transpose()) - Mat3::Identity(); }
};

} // namespace flexgraph::fem
