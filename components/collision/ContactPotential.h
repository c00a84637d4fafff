#pragma once
/// The contact energy of one primitive pair, as a function of its gap
/// d = sqrt(D) - thickness (m), D the pair's squared distance
/// (PrimitiveDistance.h) and the thickness the sum of the primitives' radii
/// (spheres) and proximities.
///
/// The log-penalty, with k the stiffness (N/m) and d_c the contact distance (m):
///     phi(d) = k d_c^2 (d/d_c - 1 - ln(d/d_c))    0 < d < d_c
///     phi(d) = 0                                  d >= d_c
///     phi(d) = infinity                           d <= 0
///     -phi'(d) = k (d_c - d) d_c / d    (N: the force pushing the pair apart)
///     phi''(d) = k d_c^2 / d^2
/// At first touch (d just below d_c) the force is SOFA's penalty,
/// k (d_c - d), and the stiffness k; as d falls it grows without bound, so
/// the energy is a barrier (as IPC's, Li et al. 2020) and no configuration
/// of finite energy has the pair touching. phi is convex and C1; its second
/// derivative jumps from 0 to k at d = d_c, as the obstacle penalty's does.
///
/// pairPotential() chains phi through d(x): with s = sqrt(D),
///     ds/dx = D'/(2 s),  d2s/dx2 = D''/(2 s) - D' D'^T/(4 s^3)
///     dE/dx = phi' ds/dx,  d2E/dx2 = phi'' ds/dx ds/dx^T + phi' d2s/dx2
/// exactly (the Hessian is indefinite where phi' < 0 curves it sideways;
/// Newton's regularisation handles that, as for the obstacles' curvature).

#include <cmath>
#include <limits>

#include "components/collision/PrimitiveDistance.h"

namespace flexgraph::collision {

class LogPenalty {
public:
    LogPenalty() = default;
    LogPenalty(double stiffness, double contactDistance)
        : k_(stiffness)
        , dc_(contactDistance) {}

    double stiffness() const { return k_; }
    double contactDistance() const { return dc_; }

    double energy(double d) const {
        if (!(d > 0))
            return std::numeric_limits<double>::infinity();
        if (d >= dc_)
            return 0;
        const double s = d / dc_;
        return k_ * dc_ * dc_ * (s - 1 - std::log(s));
    }
    double derivative(double d) const { return d >= dc_ ? 0.0 : k_ * dc_ * (1 - dc_ / d); }
    double secondDerivative(double d) const { return d >= dc_ ? 0.0 : k_ * dc_ * dc_ / (d * d); }

private:
    double k_ = 0, dc_ = 0;
};

/// E, dE/dx and d2E/dx2 of one pair of N vertices.
template <int N>
struct PairTerm {
    double energy = 0;
    double gap = 0; ///< d (m)
    Eigen::Matrix<double, 3 * N, 1> gradient;
    Eigen::Matrix<double, 3 * N, 3 * N> hessian;
};

/// The pair's term from its squared distance; false (and `out` unset but for
/// the gap and energy) when it is out of contact (d >= d_c) or touching
/// (d <= 0, energy infinite).
template <int N>
bool pairPotential(const LogPenalty& phi, const SquaredDistance<N>& distance, double thickness, bool withHessian,
                   PairTerm<N>& out) {
    const double s = std::sqrt(distance.value);
    out.gap = s - thickness;
    out.energy = phi.energy(out.gap);
    if (out.energy == 0 || !std::isfinite(out.energy))
        return false;
    const double d1 = phi.derivative(out.gap);
    const Eigen::Matrix<double, 3 * N, 1> ds = distance.gradient / (2 * s);
    out.gradient = d1 * ds;
    if (withHessian)
        out.hessian = phi.secondDerivative(out.gap) * ds * ds.transpose() +
                      d1 * (distance.hessian / (2 * s) - ds * ds.transpose() / s);
    return true;
}

} // namespace flexgraph::collision
