/// Additive CCD: see AdditiveCCD.h.

#include "components/collision/AdditiveCCD.h"

#include <algorithm>
#include <cmath>

#include "components/collision/PrimitiveDistance.h"

namespace flexgraph::collision {

namespace {

/// The search for a pair of N vertices whose first `firstCount` belong to
/// the first primitive; `squaredDistance` maps positions to D.
template <int N, class SquaredDistanceOf>
double additiveImpact(const std::array<Vec3, N>& x, std::array<Vec3, N> dx, int firstCount, double thickness,
                      double tMax, const CcdSettings& settings, SquaredDistanceOf&& squaredDistance) {
    // A common translation changes no distance: remove the mean displacement.
    Vec3 mean = Vec3::Zero();
    for (const Vec3& d : dx)
        mean += d;
    mean /= N;
    double first = 0, second = 0;
    for (int i = 0; i < N; ++i) {
        dx[i] -= mean;
        double& bound = i < firstCount ? first : second;
        bound = std::max(bound, dx[i].norm());
    }
    const double speed = first + second;

    const auto gapAt = [&](double t) {
        std::array<Vec3, N> xt;
        for (int i = 0; i < N; ++i)
            xt[i] = x[i] + t * dx[i];
        return std::sqrt(squaredDistance(xt)) - thickness;
    };
    double gap = gapAt(0);
    if (!(gap > 0))
        return 0;
    if (speed == 0)
        return tMax;
    const double stopBelow = settings.keep * gap;
    double t = 0;
    for (int k = 0; k < settings.maxIterations; ++k) {
        const double step = 0.9 * gap / speed; // the pair cannot touch within gap / speed
        if (t + step >= tMax)
            return tMax;
        t += step;
        gap = gapAt(t);
        if (gap < stopBelow)
            return t;
    }
    return t;
}

} // namespace

double pointTriangleImpact(const std::array<Vec3, 4>& x, const std::array<Vec3, 4>& dx, double thickness, double tMax,
                           const CcdSettings& settings) {
    return additiveImpact<4>(x, dx, 1, thickness, tMax, settings, [](const std::array<Vec3, 4>& y) {
        return pointTriangleSquaredDistance(y[0], y[1], y[2], y[3]);
    });
}

double edgeEdgeImpact(const std::array<Vec3, 4>& x, const std::array<Vec3, 4>& dx, double thickness, double tMax,
                      const CcdSettings& settings) {
    return additiveImpact<4>(x, dx, 2, thickness, tMax, settings, [](const std::array<Vec3, 4>& y) {
        return edgeEdgeSquaredDistance(y[0], y[1], y[2], y[3]);
    });
}

double pointEdgeImpact(const std::array<Vec3, 3>& x, const std::array<Vec3, 3>& dx, double thickness, double tMax,
                       const CcdSettings& settings) {
    return additiveImpact<3>(x, dx, 1, thickness, tMax, settings,
                             [](const std::array<Vec3, 3>& y) { return pointEdgeSquaredDistance(y[0], y[1], y[2]); });
}

double pointPointImpact(const std::array<Vec3, 2>& x, const std::array<Vec3, 2>& dx, double thickness, double tMax,
                        const CcdSettings& settings) {
    return additiveImpact<2>(x, dx, 1, thickness, tMax, settings,
                             [](const std::array<Vec3, 2>& y) { return (y[0] - y[1]).squaredNorm(); });
}

} // namespace flexgraph::collision
