#pragma once
/// Corotated linear elasticity with the exact energy (SOFA's corotational
/// tetrahedron, TetrahedronFEMForceField method="polar" and "svd"):
///   W(F) = mu |F - R|^2 + lambda/2 tr^2(R^T F - I)                 (J/m^3)
/// with R the rotation of F's rotation-variant SVD F = U S V^T, R = U V^T
/// (SignedSvd.h): F's polar rotation when det F > 0. With S's entries s_i,
///   W = mu sum (s_i - 1)^2 + lambda/2 (sum s_i - 3)^2,
///   P = dW/dF = U diag(w_i) V^T = 2 mu (F - R) + lambda tr(R^T F - I) R,
///   w_i = 2 mu (s_i - 1) + lambda (sum s - 3),
/// which is SOFA's corotated force R K (R^T x - x0) per element: the dR terms
/// of the gradient vanish because R^T F - I is symmetric. The tangent dP/dF
/// contains dR/dF exactly, through the isotropic-function formula in the SVD
/// basis (Teran et al. 2005; Smith et al. 2019): dW/ds_i ds_j on the diagonal,
/// and for each pair i < j the 2 x 2 block on (M_ij, M_ji) with eigenvalues
///   flip  (w_i - w_j)/(s_i - s_j) = 2 mu              (exact, no division)
///   twist (w_i + w_j)/(s_i + s_j)                     (the dR/dF part)
/// mu, lambda are the Lame parameters (Pa).
///
/// `invertible` false (polar): an element with det F <= 0 has infinite
/// energy (and NaN stress and tangent), as flexgraph's hyperelastic
/// materials, so line searches back off from inversion. true (svd): the
/// signed SVD gives a finite energy, force and tangent for inverted elements
/// too (s_3 < 0 pushes the element back); R then jumps where s_2 = -s_3, and
/// the twist eigenvalue's denominator is kept away from 0 there by
/// minimumTwistDenominator.
///
/// Evaluation: R by the polar Newton iteration (PolarRotation.h) where F is
/// well conditioned, and the tangent in closed form from R and S = R^T F,
///   dP/dF = 2 mu I + lambda vec(R) vec(R)^T
///           + (lambda tr(S - I) - 2 mu) T^T (tr(S) I - S)^-1 T,
/// T vec(dF) = axial(R^T dF - dF^T R) (the same twist eigenvalues as above,
/// in F's own basis); elsewhere (inverted, nearly flat) by the signed SVD.
/// The two agree to round-off (tests/unit/test_corotated_elastic.cpp); the
/// iteration is several times cheaper than Eigen's 3 x 3 JacobiSVD.

#include "components/fem/material/HyperelasticTensor.h"
#include "components/fem/material/SignedSvd.h"

namespace flexgraph::fem {

struct CorotatedElastic {
    double mu = 0;           ///< shear modulus (Pa)
    double lambda = 0;       ///< first Lame parameter (Pa)
    bool invertible = false; ///< svd (true) or polar (false)

    /// |s_i + s_j| below this is replaced by it (keeping the sign) in the twist eigenvalue.
    static constexpr double minimumTwistDenominator = 1e-6;

    struct Evaluation {
        double energy = 0; ///< W (J/m^3), +infinity when not invertible and det F <= 0
        Mat3 stress;       ///< P (Pa)
        Mat9 tangent;      ///< dP/dF (Pa), only when asked for
    };

    double energy(const Mat3& F) const;
    Mat3 stress(const Mat3& F) const;
    Mat9 tangent(const Mat3& F) const;
    /// All three from one rotation; the tangent only when withTangent.
    Evaluation evaluate(const Mat3& F, bool withTangent) const;
    /// The same from the signed SVD, whatever F: the path of inverted and
    /// nearly flat elements, and the reference the iteration is tested against.
    Evaluation evaluateBySvd(const Mat3& F, bool withTangent) const;

    /// R (the rotation of the signed SVD) and the corotated strain R^T F - I (symmetric).
    static Mat3 corotatedStrain(const Mat3& F);

private:
    bool outOfRange(const Mat3& F) const { return !invertible && !(F.determinant() > 0); }
    double energyOf(const Vec3& s) const;
    Vec3 principalStress(const Vec3& s) const;
    Mat9 tangentOf(const SignedSvd& svd) const;
    /// evaluate() through polarRotation; false when F is left to the SVD.
    static Evaluation outOfRangeEvaluation(bool withTangent);
    bool evaluateByPolarIteration(const Mat3& F, bool withTangent, Evaluation& e) const;
};

} // namespace flexgraph::fem
