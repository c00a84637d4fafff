#pragma once
/// The orientation part of a hand's control law: a rotational spring with
/// world-axis stiffnesses k = (kx, ky, kz) (N m/rad) pulling a frame R
/// towards a reference R_ref.
///
///   psi = log(R R_ref^T)                  the rotation vector from the reference (rad)
///   E   = 1/2 psi^T A psi,  A = diag(k)   (J)
///   g   = dE/dw = J^T A psi,  J = J_l^-1(psi)     (N m; w: left perturbation R <- exp(w) R)
///   H   = sym(J^T A J + M J),  M = d(J(psi)^T b)/dpsi at b = A psi
/// H is the symmetric part of dg/dw, which is the Hessian along the
/// retraction (ForceField.h). With equal k, g = k psi and H = k sym(J), as in
/// RestShapeSpringsForceField. The energy is continuous for |psi| < pi; at pi
/// the shorter rotation changes side.

#include "framework/math/Types.h"

namespace flexgraph::rotational_spring {

double energy(const Vec3& psi, const Vec3& k);
Vec3 gradient(const Vec3& psi, const Vec3& k);
Mat3 hessian(const Vec3& psi, const Vec3& k);

} // namespace flexgraph::rotational_spring
