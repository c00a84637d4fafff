#include "components/controller/RotationalSpring.h"

#include <cmath>

#include "framework/math/Rotation.h"

namespace flexgraph::rotational_spring {

namespace {

/// c(a) = 1/a^2 - (1 + cos a)/(2 a sin a), the S^2 coefficient of J_l^-1,
/// and c'(a)/a; series below 0.1 rad, where the closed forms cancel.
struct Coefficients {
    double c, dcOverA;
};

Coefficients coefficients(double a) {
    const double a2 = a * a;
    if (a < 0.1)
        return {1.0 / 12.0 + a2 / 720.0 + a2 * a2 / 30240.0, 1.0 / 360.0 + a2 / 7560.0 + a2 * a2 / 201600.0};
    const double half = 0.5 * a, s = std::sin(half), cot = std::cos(half) / s;
    return {1.0 / a2 - cot / (2.0 * a), -2.0 / (a2 * a2) + 1.0 / (4.0 * a2 * s * s) + cot / (2.0 * a2 * a)};
}

/// J_l^-1(psi) = I - S/2 + c S^2 with S = [psi]x.
Mat3 inverseJacobian(const Vec3& psi, double c) {
    const Mat3 s = rotation::skew(psi);
    return Mat3::Identity() - 0.5 * s + c * s * s;
}

} // namespace

double energy(const Vec3& psi, const Vec3& k) {
    return 0.5 * psi.dot(k.cwiseProduct(psi));
}

Vec3 gradient(const Vec3& psi, const Vec3& k) {
    const Coefficients co = coefficients(psi.norm());
    return inverseJacobian(psi, co.c).transpose() * k.cwiseProduct(psi);
}

Mat3 hessian(const Vec3& psi, const Vec3& k) {
    const Coefficients co = coefficients(psi.norm());
    const Mat3 j = inverseJacobian(psi, co.c);
    const Vec3 b = k.cwiseProduct(psi);
    const double pb = psi.dot(b), a2 = psi.squaredNorm();
    // M = d(J^T b)/dpsi for J^T b = b + psi x b / 2 + c psi x (psi x b), b held fixed.
    const Mat3 m = -0.5 * rotation::skew(b) + co.dcOverA * (pb * psi - a2 * b) * psi.transpose() +
                   co.c * (pb * Mat3::Identity() + psi * b.transpose() - 2.0 * b * psi.transpose());
    const Mat3 d = j.transpose() * k.asDiagonal() * j + m * j;
    return 0.5 * (d + d.transpose());
}

} // namespace flexgraph::rotational_spring
