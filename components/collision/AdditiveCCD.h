#pragma once
/// Continuous collision detection for the line search: how far along a
/// linear motion x_i(t) = x_i + t dx_i (t in [0, t_max]) a primitive pair
/// can go with its gap d(t) = sqrt(D(x(t))) - thickness staying positive.
///
/// Additive CCD (Li, Kaufman, Zorin, Jiang 2021, "Codimensional Incremental
/// Potential Contact", section 5): with the common translation removed from
/// the displacements, the closest points approach each other at most at
///     l = max_i |dx_i| (first primitive) + max_j |dx_j| (second)
/// per unit t, so from a gap d the pair cannot touch before t + d / l. The
/// search advances by 0.9 d / l, re-measures d, and stops as soon as d has
/// fallen below a fraction (`keep`) of its starting gap, returning the t
/// reached: every t' in [0, t] has d(t') > 0, and d(t) >= 0.1 keep d(0).
/// It returns t_max when the motion ends before that: then the pair does not
/// touch on [0, t_max] at all. It is conservative and robust (no root
/// finding, no tolerance on a polynomial), and its cost grows as the pair
/// nears contact, which only pairs that do near contact pay.

#include <array>

#include "framework/math/Types.h"

namespace flexgraph::collision {

struct CcdSettings {
    double keep = 0.1;         ///< the fraction of the starting gap a stop keeps
    int maxIterations = 10000; ///< then the t reached is returned (still safe)
};

/// x = (p, a, b, c), displacements dx likewise.
double pointTriangleImpact(const std::array<Vec3, 4>& x, const std::array<Vec3, 4>& dx, double thickness, double tMax,
                           const CcdSettings& settings = {});
/// x = (a0, a1, b0, b1).
double edgeEdgeImpact(const std::array<Vec3, 4>& x, const std::array<Vec3, 4>& dx, double thickness, double tMax,
                      const CcdSettings& settings = {});
/// x = (p, a, b).
double pointEdgeImpact(const std::array<Vec3, 3>& x, const std::array<Vec3, 3>& dx, double thickness, double tMax,
                       const CcdSettings& settings = {});
/// x = (p, q).
double pointPointImpact(const std::array<Vec3, 2>& x, const std::array<Vec3, 2>& dx, double thickness, double tMax,
                        const CcdSettings& settings = {});

} // namespace flexgraph::collision
