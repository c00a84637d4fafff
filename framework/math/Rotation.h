#pragma once
/// SO(3) helpers for Rigid3 states. A rotation increment is a world-frame
/// rotation vector w (rad): R <- exp([w]x) R, the left retraction used by every
/// solver and by the finite-difference harness.

#include "framework/math/Types.h"

namespace flexgraph::rotation {

/// [v]x, the cross-product matrix: skew(v) * u = v x u.
Mat3 skew(const Vec3& v);

/// exp([w]x) as a quaternion; exact for any |w|, stable near zero.
Quat expMap(const Vec3& w);

/// The rotation vector w with |w| <= pi such that exp([w]x) = q.
Vec3 logMap(const Quat& q);

/// Left-perturbs an orientation: exp([w]x) * q, renormalised.
Quat retract(const Quat& q, const Vec3& w);

/// Inverse of the left Jacobian of SO(3): for theta = log(R R0^T), a left
/// perturbation dphi of R changes theta by invLeftJacobian(theta) * dphi.
Mat3 invLeftJacobian(const Vec3& theta);

/// theta = logMap(q) and invLeftJacobian(theta) together, without
/// trigonometric calls beyond the log's atan2: with q = (cos(a/2),
/// sin(a/2) u), (1 + cos a) / (2 a sin a) = cot(a/2) / (2 a) = w / (2 a |v|).
/// Equal to the two separate calls to round-off.
Vec3 logMapWithInvLeftJacobian(const Quat& q, Mat3& inverseJacobian);

} // namespace flexgraph::rotation
