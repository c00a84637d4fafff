#include "framework/math/Rotation.h"

#include <cmath>

namespace flexgraph::rotation {

Mat3 skew(const Vec3& v) {
    Mat3 m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

Quat expMap(const Vec3& w) {
    const double angle = w.norm();
    const double half = 0.5 * angle;
    // sin(a/2)/a by its Taylor series near zero keeps full precision.
    const double s = angle < 1e-8 ? 0.5 - angle * angle / 48.0 : std::sin(half) / angle;
    return Quat(std::cos(half), s * w.x(), s * w.y(), s * w.z());
}

Vec3 logMap(const Quat& qIn) {
    Quat q = qIn.normalized();
    if (q.w() < 0)
        q.coeffs() = -q.coeffs(); // same rotation, angle in [0, pi]
    const Vec3 v = q.vec();
    const double s = v.norm();
    if (s < 1e-12)
        return 2.0 * v; // first order; exact to rounding at this size
    const double angle = 2.0 * std::atan2(s, q.w());
    return (angle / s) * v;
}

Quat retract(const Quat& q, const Vec3& w) {
    return (expMap(w) * q).normalized();
}

Mat3 invLeftJacobian(const Vec3& theta) {
    const double a = theta.norm();
    const Mat3 k = skew(theta);
    // J_l^{-1} = I - K/2 + (1/a^2 - (1 + cos a) / (2 a sin a)) K^2
    double c;
    if (a < 1e-5)
        c = 1.0 / 12.0 + a * a / 720.0;
    else
        c = 1.0 / (a * a) - (1.0 + std::cos(a)) / (2.0 * a * std::sin(a));
    return Mat3::Identity() - 0.5 * k + c * k * k;
}

Vec3 logMapWithInvLeftJacobian(const Quat& qIn, Mat3& inverseJacobian) {
    Quat q = qIn.normalized();
    if (q.w() < 0)
        q.coeffs() = -q.coeffs(); // same rotation, angle in [0, pi]
    const Vec3 v = q.vec();
    const double s = v.norm();
    Vec3 theta;
    double a = 0;
    if (s < 1e-12) {
        theta = 2.0 * v; // as logMap
        a = theta.norm();
    } else {
        a = 2.0 * std::atan2(s, q.w());
        theta = (a / s) * v;
    }
    // J_l^{-1} = I - K/2 + c K^2, c as in invLeftJacobian (same series below 1e-5).
    const double c = a < 1e-5 ? 1.0 / 12.0 + a * a / 720.0 : 1.0 / (a * a) - q.w() / (2.0 * a * s);
    const Mat3 k = skew(theta);
    inverseJacobian = Mat3::Identity() - 0.5 * k + c * k * k;
    return theta;
}

} // namespace flexgraph::rotation
