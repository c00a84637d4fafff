#pragma once
/// The corotated linear membrane: the energy of a triangle's 3 x 2 deformation
/// gradient F (RestTriangle.h) whose gradient is the corotational plane-stress
/// force of Nesme, Payan and Faure (2005) with the polar rotation.
///
/// Polar factors of a rank-2 F: F = R S, R (3 x 2) with orthonormal columns, S
/// (2 x 2) symmetric positive definite. With C = F^T F, J = sqrt(det C) =
/// |f1 x f2| (the area ratio) and t = tr S = sqrt(tr C + 2 J):
///     S = (C + J I) / t,    R = F S^-1 = F (t I - S) / J.
/// Energy per reference volume (J/m^3), e = PlaneElasticity:
///     W(F) = mu |F - R|^2 + lambda*/2 tr^2(R^T F - I) = mu |S - I|^2 + lambda*/2 (t - 2)^2
/// First Piola stress (Pa): P = dW/dF = R sigma(S - I) = 2 mu (F - R) + lambda* (t - 2) R.
///   (W depends on F through S only and sigma(S - I) commutes with S, so the
///   terms of dR vanish: tr(sigma dS) = tr(sigma R^T dF).)
/// Tangent (6 x 6, vec of the columns): with c = lambda* (t - 2) - 2 mu,
///     A = dP/dF = 2 mu I + lambda* r r^T + c dR/dF,   r = vec(R),
///     dR/dF = g g^T / t + S^-1 (x) n n^T,              g = vec([r2, -r1]),
/// n = (f1 x f2) / J the current normal. The first term is the in-plane spin
/// (R^T dR = w [[0, -1], [1, 0]], w = (r2.df1 - r1.df2) / t), the second the
/// turning of the plane (n^T dR = n^T dF S^-1). dR/dF is the Hessian of tr S,
/// a convex function of F (the sum of the singular values), so it is symmetric
/// and positive semi-definite. Along the normal, A is 2 mu + c / s_i = sigma_i /
/// s_i for the principal stretches s_i and stresses sigma_i of sigma(S - I): the
/// geometric stiffness of the sheet's tension, zero at rest and negative in
/// compression (the sheet wrinkles), as it should be.
/// Rigid motions give S = I: W = 0 and P = 0 whatever the rotation.

#include <optional>

#include "components/shell/PlaneElasticity.h"
#include "components/shell/RestTriangle.h"

namespace flexgraph::shell {

struct PolarFactors {
    Mat32 rotation;       ///< R
    Mat2 stretch;         ///< S
    double trace = 0;     ///< t = tr S
    double areaRatio = 0; ///< J = det S
    Vec3 normal;          ///< n, the unit normal of the current triangle
};

/// The polar factors of F, or nothing when F has rank < 2 (the current
/// triangle is flat: its corners collinear) or is not finite.
std::optional<PolarFactors> polarFactors(const Mat32& F);

/// W (J/m^3).
double corotatedEnergy(const PlaneElasticity& e, const PolarFactors& p);
/// P = R sigma(S - I) (Pa).
Mat32 corotatedStress(const PlaneElasticity& e, const PolarFactors& p);
/// A = dP/dF (Pa).
Mat6 corotatedTangent(const PlaneElasticity& e, const PolarFactors& p);

} // namespace flexgraph::shell
