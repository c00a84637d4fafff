#pragma once
/// Regularised Coulomb friction as a potential of the step's displacement
/// (IPC's lagged friction, Li et al. 2020), for one contact point:
///     D(x) = mu lambda f0(|u|),   u = P (x - x0),   P = I - n0 n0^T,
/// with x0, the normal n0 and the normal force lambda (N) frozen at the step
/// start ("lagged"), and f0 IPC's C2 smoothing of |u| below eps (m):
///     f0(y) = -y^3 / (3 eps^2) + y^2 / eps + eps / 3    (y < eps),   y otherwise,
///     f1 = f0' = 2 y / eps - y^2 / eps^2                (y < eps),   1 otherwise.
/// The friction force -dD/dx = -mu lambda f1(y) u / y opposes the tangential
/// displacement and is mu lambda once sliding (y >= eps, i.e. speed >=
/// eps / h); below that it is a stiff spring (sticking). Its Hessian
///     mu lambda [ f1/y P + (f1' - f1/y) / y^2 u u^T ]
/// is positive semi-definite in both regimes.

#include "framework/math/Types.h"

namespace flexgraph {

/// What is frozen at the step start for one (point, obstacle) contact.
struct FrictionAnchor {
    bool active = false;
    double normalForce = 0;        ///< lambda (N)
    Vec3 start = Vec3::Zero();     ///< x0 (m)
    Mat3 projector = Mat3::Zero(); ///< P = I - n0 n0^T
};

/// D at x; adds -dD/dx to `force` and, if `stiffness` is not null, d2D/dx2 to it.
inline double addFriction(const FrictionAnchor& a, const Vec3& x, double mu, double eps, Vec3& force, Mat3* stiffness) {
    const Vec3 u = a.projector * (x - a.start);
    const double y = u.norm(), scale = mu * a.normalForce;
    if (y >= eps) {
        force -= scale * u / y;
        if (stiffness != nullptr)
            *stiffness += scale / y * (a.projector - u * u.transpose() / (y * y));
        return scale * y;
    }
    const double f1OverY = 2.0 / eps - y / (eps * eps);
    force -= scale * f1OverY * u;
    if (stiffness != nullptr) {
        *stiffness += scale * f1OverY * a.projector;
        if (y > 0)
            *stiffness -= scale / (eps * eps * y) * u * u.transpose(); // (f1' - f1/y) / y^2 = -1 / (eps^2 y)
    }
    return scale * (-y * y * y / (3 * eps * eps) + y * y / eps + eps / 3);
}

} // namespace flexgraph
