// Collision kernels (components/collision): the closest points and squared
// distances of the primitive pairs against brute-force sampling and the
// optimality conditions of the convex problems they solve; their gradients
// and Hessians against central differences inside each region of closest
// features; the log-penalty against its definition (and the work of its
// force); the pair potential against finite differences of its energy;
// additive CCD against densely sampled gaps and crossing times known by
// construction.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <random>
#include <type_traits>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "components/collision/AdditiveCCD.h"
#include "components/collision/ContactPotential.h"
#include "components/collision/PrimitiveDistance.h"

namespace flexgraph::collision {
namespace {

using Region = TriangleClosest::Region;
using Rng = std::mt19937;

constexpr double inf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------
// Random geometry

double uniform(Rng& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vec3 randomPoint(Rng& rng, double halfSize = 1) {
    Vec3 v; // one coordinate after the other: the order of a call's arguments is unspecified
    for (int i = 0; i < 3; ++i)
        v[i] = uniform(rng, -halfSize, halfSize);
    return v;
}

/// Uniform on the unit sphere (rejection from the ball).
Vec3 randomUnit(Rng& rng) {
    for (;;) {
        const Vec3 v = randomPoint(rng);
        const double n = v.norm();
        if (n > 0.1 && n <= 1)
            return v / n;
    }
}

/// A unit vector perpendicular to `axis`.
Vec3 randomPerpendicular(Rng& rng, const Vec3& axis) {
    const Vec3 e = axis.normalized();
    for (;;) {
        const Vec3 v = randomUnit(rng);
        const Vec3 p = v - v.dot(e) * e;
        if (p.norm() > 0.1)
            return p.normalized();
    }
}

double cosine(const Vec3& u, const Vec3& v) {
    return u.dot(v) / (u.norm() * v.norm());
}

/// A unit vector u with cos(u, axis) >= minCosine and |cos(u, avoid)| <= maxCosineToAvoid.
Vec3 randomUnitToward(Rng& rng, const Vec3& axis, double minCosine, const Vec3& avoid = Vec3::Zero(),
                      double maxCosineToAvoid = 1) {
    for (;;) {
        const Vec3 u = randomUnit(rng);
        if (cosine(u, axis) >= minCosine && (avoid.norm() == 0 || std::abs(cosine(u, avoid)) <= maxCosineToAvoid))
            return u;
    }
}

/// A triangle in [-1, 1]^3 with every angle above 25 degrees and every side above 0.5, so that configurations built
/// inside one of its regions keep a wide margin from the others.
std::array<Vec3, 3> wellShapedTriangle(Rng& rng) {
    const double cosMax = std::cos(25 * M_PI / 180);
    for (;;) {
        const std::array<Vec3, 3> t{randomPoint(rng), randomPoint(rng), randomPoint(rng)};
        bool ok = true;
        for (int i = 0; i < 3; ++i) {
            const Vec3 e1 = t[(i + 1) % 3] - t[i], e2 = t[(i + 2) % 3] - t[i];
            ok = ok && cosine(e1, e2) < cosMax && e1.norm() > 0.5;
        }
        if (ok)
            return t;
    }
}

/// Barycentric weights with each weight at least `minWeight`.
Vec3 interiorWeights(Rng& rng, double minWeight) {
    for (;;) {
        const double v = uniform(rng, 0, 1), w = uniform(rng, 0, 1), u = 1 - v - w;
        if (u >= minWeight && v >= minWeight && w >= minWeight)
            return Vec3(u, v, w);
    }
}

const char* regionName(Region region) {
    switch (region) {
    case Region::VertexA:
        return "vertex A";
    case Region::VertexB:
        return "vertex B";
    case Region::VertexC:
        return "vertex C";
    case Region::EdgeAB:
        return "edge AB";
    case Region::EdgeBC:
        return "edge BC";
    case Region::EdgeCA:
        return "edge CA";
    case Region::Face:
        return "face";
    }
    return "?";
}

// ---------------------------------------------------------------------------
// Brute-force references

/// The exact squared distance from p to segment (a, b), by the clamped projection.
double segmentReference(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 e = b - a;
    const double length2 = e.squaredNorm();
    const double t = length2 > 0 ? std::clamp((p - a).dot(e) / length2, 0.0, 1.0) : 0.0;
    return (p - a - t * e).squaredNorm();
}

/// The minimum of |p - y|^2 over the nodes y = a + (i/n)(b - a) + (j/n)(c - a), i + j <= n, and the exact closest
/// points of the three edges. Every point of the triangle lies within (|b - a| + |c - a|) / n of a node (round both
/// parameters down), so the sampled distance exceeds the true one by at most that.
double sampledTriangleSquaredDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int n) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    double best = inf;
    for (int i = 0; i <= n; ++i) {
        const Vec3 row = ap - (double(i) / n) * ab;
        for (int j = 0; i + j <= n; ++j)
            best = std::min(best, (row - (double(j) / n) * ac).squaredNorm());
    }
    return std::min({best, segmentReference(p, a, b), segmentReference(p, b, c), segmentReference(p, c, a)});
}

/// The minimum of |a(s) - b(t)|^2 over an (n+1) x (n+1) grid of [0, 1]^2. The closest node to the minimiser is within
/// 1/(2n) in s and in t, so the sampled distance exceeds the true one by at most (|a1 - a0| + |b1 - b0|) / (2n).
double sampledSegmentsSquaredDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1, int n) {
    const Vec3 d1 = a1 - a0, d2 = b1 - b0, r0 = a0 - b0;
    double best = inf;
    for (int i = 0; i <= n; ++i) {
        const Vec3 row = r0 + (double(i) / n) * d1;
        for (int j = 0; j <= n; ++j)
            best = std::min(best, (row - (double(j) / n) * d2).squaredNorm());
    }
    return best;
}

/// The distance of two segments to round-off, as a second reference: the distance from a0 + s (a1 - a0) to segment
/// B is convex in s, so a ternary search over s finds its minimum.
double refinedSegmentsDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
    const auto at = [&](double s) {
        return segmentReference(a0 + s * (a1 - a0), b0, b1);
    };
    double lo = 0, hi = 1;
    for (int i = 0; i < 200; ++i) {
        const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (at(m1) < at(m2))
            hi = m2;
        else
            lo = m1;
    }
    return std::sqrt(std::min({at(lo), at(0), at(1)}));
}

// ---------------------------------------------------------------------------
// Closest points

/// The weights a region allows to be nonzero: exactly the vertex's for a vertex, the edge's two for an edge, all for
/// the face.
void expectRegionMatchesWeights(const TriangleClosest& tc) {
    const Vec3& w = tc.weights;
    const auto expectSupport = [&](bool u, bool v, bool x) {
        const std::array<bool, 3> support{u, v, x};
        for (int i = 0; i < 3; ++i) {
            if (support[i])
                EXPECT_GT(w[i], 0) << regionName(tc.region) << " weights " << w.transpose();
            else
                EXPECT_EQ(w[i], 0) << regionName(tc.region) << " weights " << w.transpose();
        }
    };
    switch (tc.region) {
    case Region::VertexA:
        expectSupport(true, false, false);
        EXPECT_EQ(w[0], 1);
        break;
    case Region::VertexB:
        expectSupport(false, true, false);
        EXPECT_EQ(w[1], 1);
        break;
    case Region::VertexC:
        expectSupport(false, false, true);
        EXPECT_EQ(w[2], 1);
        break;
    case Region::EdgeAB:
        expectSupport(true, true, false);
        break;
    case Region::EdgeBC:
        expectSupport(false, true, true);
        break;
    case Region::EdgeCA:
        expectSupport(true, false, true);
        break;
    case Region::Face:
        expectSupport(true, true, true);
        break;
    }
}

/// How closestOnTriangle at one point compares with the references.
struct TriangleCheck {
    double excessOverBound = 0; ///< (sampled - returned distance) / the grid's bound, in [0, 1] if right
    double optimality = 0;      ///< max over vertices y of (p - q).(y - q) / (|p - q| |y - q|), <= 0 if optimal
    Region region = Region::Face;
};

constexpr int triangleGrid = 400;

/// closestOnTriangle(p, a, b, c): a point of the triangle (weights >= 0, summing to 1, point = u a + v b + w c) whose
/// label matches its weights, no farther than any sample and nearer by at most the grid's bound, and optimal for the
/// convex problem: (p - q).(y - q) <= 0 at every vertex y.
TriangleCheck checkClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const TriangleClosest tc = closestOnTriangle(p, a, b, c);
    const Vec3& w = tc.weights;
    const double scale = std::max({a.norm(), b.norm(), c.norm(), 1.0});
    EXPECT_GE(w.minCoeff(), 0) << w.transpose();
    EXPECT_NEAR(w.sum(), 1, 4e-16);
    EXPECT_LE((tc.point - (w[0] * a + w[1] * b + w[2] * c)).norm(), 1e-15 * scale);
    expectRegionMatchesWeights(tc);

    const double d = (p - tc.point).norm();
    const double sampled = std::sqrt(sampledTriangleSquaredDistance(p, a, b, c, triangleGrid));
    const double bound = ((b - a).norm() + (c - a).norm()) / triangleGrid;
    EXPECT_LE(d, sampled + 1e-13 * scale) << "a sample is nearer than the returned point";
    EXPECT_LE(sampled - d, bound) << "the returned point is nearer than the triangle allows";
    EXPECT_NEAR(pointTriangleSquaredDistance(p, a, b, c), d * d, 1e-15 * (scale * scale + d * d));

    TriangleCheck check;
    check.region = tc.region;
    check.excessOverBound = bound > 0 ? (sampled - d) / bound : 0;
    check.optimality = -inf;
    for (const Vec3& y : {a, b, c}) {
        const double dot = (p - tc.point).dot(y - tc.point);
        EXPECT_LE(dot, 1e-13 * scale * (scale + d)) << "not optimal towards vertex " << y.transpose();
        const double norms = d * (y - tc.point).norm();
        if (norms > 0)
            check.optimality = std::max(check.optimality, dot / norms);
    }
    return check;
}

TEST(CollisionKernels, ClosestOnTriangleMatchesBruteForce) {
    Rng rng(101);
    std::array<int, 7> hits{};
    double worstExcess = 0, worstOptimality = -inf;
    for (int k = 0; k < 150; ++k) {
        // Any triangle in the box, obtuse and slim ones included.
        const Vec3 a = randomPoint(rng), b = randomPoint(rng), c = randomPoint(rng);
        const Vec3 n = (b - a).cross(c - a).normalized(), centroid = (a + b + c) / 3;
        for (int m = 0; m < 4; ++m) {
            // Points anywhere around, and points near the plane over and beside the triangle (edges, vertices).
            Vec3 p;
            if (m < 2) {
                p = centroid + randomPoint(rng, 1.5);
            } else {
                const double v = uniform(rng, -0.5, 1.5), w = uniform(rng, -0.5, 1.5);
                p = a + v * (b - a) + w * (c - a) + uniform(rng, -0.1, 0.1) * n;
            }
            SCOPED_TRACE(::testing::Message() << "p " << p.transpose() << " a " << a.transpose() << " b "
                                              << b.transpose() << " c " << c.transpose());
            const TriangleCheck check = checkClosestOnTriangle(p, a, b, c);
            ++hits[int(check.region)];
            worstExcess = std::max(worstExcess, check.excessOverBound);
            worstOptimality = std::max(worstOptimality, check.optimality);
        }
    }
    std::printf("closestOnTriangle: worst (sampled - returned) / grid bound %.3g, worst optimality cosine %.3g\n",
                worstExcess, worstOptimality);
    for (int r = 0; r < 7; ++r) {
        std::printf("  %-8s %d points\n", regionName(Region(r)), hits[r]);
        EXPECT_GT(hits[r], 0) << "no point landed in region " << regionName(Region(r));
    }
}

/// Collinear and coincident vertices: the closest point of the edges.
TEST(CollisionKernels, ClosestOnDegenerateTriangleMatchesBruteForce) {
    Rng rng(102);
    const Eigen::Quaterniond rotation(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
    const Vec3 offset(0.3, -0.2, 0.1);
    // Along a line through the origin: c between a and b, c beyond b, a == b, and all three at one point.
    const std::array<std::array<double, 3>, 5> lines{
        {{0, 1, 0.4}, {0, 1, 1.7}, {-0.5, -0.5, 0.8}, {0.2, 0.2, 0.2}, {1, 0, -0.3}}};
    double worstExcess = 0;
    for (const auto& line : lines) {
        const Vec3 a = rotation * Vec3(line[0], 0, 0) + offset, b = rotation * Vec3(line[1], 0, 0) + offset,
                   c = rotation * Vec3(line[2], 0, 0) + offset;
        for (int m = 0; m < 40; ++m) {
            const Vec3 p = offset + randomPoint(rng, 2);
            SCOPED_TRACE(::testing::Message() << "p " << p.transpose() << " a " << a.transpose() << " b "
                                              << b.transpose() << " c " << c.transpose());
            worstExcess = std::max(worstExcess, checkClosestOnTriangle(p, a, b, c).excessOverBound);
        }
    }
    std::printf("degenerate triangles: worst (sampled - returned) / grid bound %.3g\n", worstExcess);
}

/// Slivers a = 0, b = (1, 0, 0), c = (along, h, 0) (rigidly moved), from well above the kernel's degeneracy threshold
/// (sin^2 of the angle at a below 1e-24, h ~ 1e-12) to below it, where the Voronoi tests work on cancelling products.
/// Exact references: a point over the face (its foot at weights >= 0.1) is |z| away; a point beside the sliver (its
/// foot 0.05 to 0.5 off the base line, so outside) is at the nearest edge. Tolerance 1e-10 m on a triangle of size 1,
/// or half the width for the slivers the kernel takes as their edges.
TEST(CollisionKernels, ClosestOnSliverTriangleIsExact) {
    Rng rng(103);
    const Eigen::Quaterniond rotation(Eigen::AngleAxisd(0.4, Vec3(2, -1, 3).normalized()));
    const Vec3 offset(0.2, -0.1, 0.3);
    const auto place = [&](const Vec3& v) -> Vec3 {
        return rotation * v + offset;
    };
    for (const double along : {0.7, 1.3, -0.4})
        for (const double height : {1e-4, 1e-5, 1e-6, 1e-8, 1e-10, 1e-13}) {
            const Vec3 a = place(Vec3::Zero()), b = place(Vec3(1, 0, 0)), c = place(Vec3(along, height, 0));
            double worst = 0;
            Vec3 worstP = Vec3::Zero();
            for (int m = 0; m < 200; ++m) {
                Vec3 local;
                double expected;
                if (m % 2) {
                    const Vec3 w = interiorWeights(rng, 0.1);
                    local = w[1] * Vec3(1, 0, 0) + w[2] * Vec3(along, height, 0);
                    local.z() = uniform(rng, -0.5, 0.5);
                    expected = std::abs(local.z());
                } else {
                    local.x() = uniform(rng, -0.6, 1.6);
                    local.y() = (m % 4 ? 1 : -1) * uniform(rng, 0.05, 0.5);
                    local.z() = uniform(rng, -0.5, 0.5);
                    expected =
                        std::sqrt(std::min({segmentReference(place(local), a, b), segmentReference(place(local), b, c),
                                            segmentReference(place(local), c, a)}));
                }
                const Vec3 p = place(local);
                const TriangleClosest tc = closestOnTriangle(p, a, b, c);
                EXPECT_GE(tc.weights.minCoeff(), 0);
                const double error = std::abs((p - tc.point).norm() - expected);
                if (error > worst) {
                    worst = error;
                    worstP = p;
                }
            }
            const TriangleClosest tc = closestOnTriangle(worstP, a, b, c);
            std::printf("sliver along %4.1f height %.0e: worst |returned - exact distance| %.3g m\n", along, height,
                        worst);
            // Below sin = 1e-5 the kernel takes a sliver as its edges, which are
            // within half its width h of any point on it.
            const double allowed = height < 1e-5 * (1 + std::abs(along)) ? 0.5 * height : 1e-10;
            EXPECT_LE(worst, allowed) << std::setprecision(17) << "sliver a " << a.transpose() << " b " << b.transpose()
                                      << " c " << c.transpose() << "\n  p " << worstP.transpose() << "\n  returned "
                                      << regionName(tc.region) << " weights " << tc.weights.transpose() << " point "
                                      << tc.point.transpose() << " at " << (worstP - tc.point).norm();
        }
}

constexpr int segmentGrid = 500;

struct SegmentsCheck {
    double excessOverBound = 0; ///< (sampled - returned distance) / the grid's bound, in [0, 1] if right
    double error = 0;           ///< |returned - refined distance|
};

/// closestOnSegments: parameters in [0, 1], edgeEdgeSquaredDistance the distance there, no farther than any sample
/// (but for `allowedError`) and nearer by at most the grid's bound, within `allowedError` of the ternary search; with
/// the first-order conditions of the box-constrained convex problem (dD/ds = 2 r.d1 and dD/dt = -2 r.d2 vanish
/// inside, point inwards at a bound) when `optimalityTolerance` is finite.
SegmentsCheck checkClosestOnSegments(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1,
                                     double allowedError = 1e-13, double optimalityTolerance = 1e-13) {
    const Eigen::Vector2d st = closestOnSegments(a0, a1, b0, b1);
    const double s = st[0], t = st[1];
    EXPECT_GE(s, 0);
    EXPECT_LE(s, 1);
    EXPECT_GE(t, 0);
    EXPECT_LE(t, 1);
    const Vec3 d1 = a1 - a0, d2 = b1 - b0;
    const Vec3 r = (a0 + s * d1) - (b0 + t * d2);
    const double d = r.norm();
    const double scale = std::max({a0.norm(), a1.norm(), b0.norm(), b1.norm(), 1.0});
    EXPECT_NEAR(edgeEdgeSquaredDistance(a0, a1, b0, b1), d * d, 1e-15 * (scale * scale + d * d));
    SquaredDistance<4> full;
    edgeEdgeSquaredDistance(a0, a1, b0, b1, full, false);
    EXPECT_NEAR(full.value, d * d, 1e-15 * (scale * scale + d * d));

    const double sampled = std::sqrt(sampledSegmentsSquaredDistance(a0, a1, b0, b1, segmentGrid));
    const double bound = (d1.norm() + d2.norm()) / (2 * segmentGrid);
    EXPECT_LE(d, sampled + allowedError * scale)
        << "a sample is nearer than the returned pair (s, t) = " << st.transpose();
    EXPECT_LE(sampled - d, bound) << "the returned pair is nearer than the segments allow";
    const double refined = refinedSegmentsDistance(a0, a1, b0, b1);
    EXPECT_NEAR(d, refined, allowedError * scale) << "(s, t) = " << st.transpose();

    if (std::isfinite(optimalityTolerance)) {
        const double gs = r.dot(d1), gt = -r.dot(d2);
        const double tolS = optimalityTolerance * scale * d1.norm(), tolT = optimalityTolerance * scale * d2.norm();
        const auto expectStationary = [](double u, double g, double tol, const char* name) {
            if (u > 0 && u < 1)
                EXPECT_NEAR(g, 0, tol) << name << " inside but dD/d" << name << " != 0";
            else if (u == 0)
                EXPECT_GE(g, -tol) << name << " = 0 but D decreases inwards";
            else
                EXPECT_LE(g, tol) << name << " = 1 but D decreases inwards";
        };
        expectStationary(s, gs, tolS, "s");
        expectStationary(t, gt, tolT, "t");
    }
    return {bound > 0 ? (sampled - d) / bound : 0, std::abs(d - refined)};
}

TEST(CollisionKernels, ClosestOnSegmentsMatchesBruteForce) {
    Rng rng(201);
    double worstExcess = 0, worstError = 0;
    const auto check = [&](const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1, const char* kind) {
        SCOPED_TRACE(::testing::Message() << kind << ": a0 " << a0.transpose() << " a1 " << a1.transpose() << " b0 "
                                          << b0.transpose() << " b1 " << b1.transpose());
        const SegmentsCheck c = checkClosestOnSegments(a0, a1, b0, b1);
        worstExcess = std::max(worstExcess, c.excessOverBound);
        worstError = std::max(worstError, c.error);
    };
    for (int k = 0; k < 150; ++k) {
        const std::array<Vec3, 4> x{randomPoint(rng), randomPoint(rng), randomPoint(rng), randomPoint(rng)};
        check(x[0], x[1], x[2], x[3], "random");
    }
    for (int k = 0; k < 40; ++k) {
        // Crossing: both pass through X, so the distance is 0.
        const Vec3 x = randomPoint(rng), d1 = randomUnit(rng), d2 = randomUnit(rng);
        const double s = uniform(rng, 0.05, 0.95), t = uniform(rng, 0.05, 0.95), l1 = uniform(rng, 0.3, 1.5),
                     l2 = uniform(rng, 0.3, 1.5);
        const Vec3 a0 = x - s * l1 * d1, b0 = x - t * l2 * d2;
        check(a0, a0 + l1 * d1, b0, b0 + l2 * d2, "crossing");
        EXPECT_LE(edgeEdgeSquaredDistance(a0, a0 + l1 * d1, b0, b0 + l2 * d2), 1e-28);
    }
    for (int k = 0; k < 60; ++k) {
        // Parallel (either orientation, overlapping or not, collinear for some).
        const Vec3 a0 = randomPoint(rng), d = randomUnit(rng);
        const double l1 = uniform(rng, 0.3, 1.5), l2 = uniform(rng, 0.3, 1.5) * (k % 2 ? 1 : -1);
        const double sideways = k % 5 == 0 ? 0.0 : uniform(rng, 0.01, 0.5);
        const Vec3 offset = sideways * randomPerpendicular(rng, d);
        const Vec3 b0 = a0 + uniform(rng, -1.5, 1.5) * d + offset;
        check(a0, a0 + l1 * d, b0, b0 + l2 * d, "parallel");
    }
    for (int k = 0; k < 20; ++k) {
        // Zero-length segments: a point against a segment, two points.
        const Vec3 a0 = randomPoint(rng), b0 = randomPoint(rng), b1 = randomPoint(rng);
        check(a0, a0, b0, b1, "point-segment");
        check(b0, b1, a0, a0, "segment-point");
        check(a0, a0, b0, b0, "point-point");
    }
    std::printf("closestOnSegments: worst (sampled - returned) / grid bound %.3g, worst |returned - refined| %.3g\n",
                worstExcess, worstError);
}

/// Segments at small angles, around the kernel's parallel threshold (sin^2 < 1e-14, ~1e-7 rad), half of them
/// crossing (true distance 0), where treating them as parallel costs most: below the threshold the returned distance
/// is off by up to ~0.4 angle x length (measured), by design; above it the general formula loses digits to
/// cancellation (~1e-9 m at 2e-7 rad).
TEST(CollisionKernels, NearlyParallelSegments) {
    Rng rng(203);
    for (const double angle : {1e-9, 3e-8, 9e-8, 2e-7, 1e-6, 1e-4}) {
        double worstError = 0, worstRelative = 0;
        for (int k = 0; k < 60; ++k) {
            const Vec3 a0 = randomPoint(rng), d = randomUnit(rng);
            const double l1 = uniform(rng, 0.3, 1.5), l2 = uniform(rng, 0.3, 1.5) * (k % 2 ? 1 : -1);
            const Vec3 tilted = (d + angle * randomPerpendicular(rng, d)).normalized();
            // Crossing: B passes through a point of A; else offset sideways.
            const Vec3 through = a0 + uniform(rng, 0.1, 0.9) * l1 * d;
            Vec3 b0 = through - uniform(rng, 0.1, 0.9) * l2 * tilted;
            if (k % 4 >= 2) {
                const double shift = uniform(rng, -1, 1.5), sideways = uniform(rng, 0.01, 0.5);
                b0 = a0 + shift * d + sideways * randomPerpendicular(rng, d);
            }
            SCOPED_TRACE(::testing::Message()
                         << "angle " << angle << " a0 " << a0.transpose() << " a1 " << (a0 + l1 * d).transpose()
                         << " b0 " << b0.transpose() << " b1 " << (b0 + l2 * tilted).transpose());
            const SegmentsCheck c = checkClosestOnSegments(a0, a0 + l1 * d, b0, b0 + l2 * tilted, inf, inf);
            // Taking them as parallel (s = 0 on the valley of the lines' distance) errs by at most the angle times
            // the length travelled along the valley.
            EXPECT_LE(c.error, angle * (l1 + std::abs(l2)));
            worstError = std::max(worstError, c.error);
            worstRelative = std::max(worstRelative, c.error / (angle * (l1 + std::abs(l2))));
        }
        std::printf("nearly parallel, %.0e rad: worst |returned - refined| %.3g m, / (angle x lengths) %.3g\n", angle,
                    worstError, worstRelative);
    }
}

/// Parallel segments with a common span: any s of the span is a minimiser; the contract picks the smallest.
TEST(CollisionKernels, ParallelSegmentsTakeTheSmallestS) {
    Rng rng(202);
    for (int k = 0; k < 50; ++k) {
        const Vec3 a0 = randomPoint(rng), d = randomUnit(rng);
        const double sideways = uniform(rng, 0.01, 0.5);
        const Vec3 offset = sideways * randomPerpendicular(rng, d);
        const double l1 = uniform(rng, 0.5, 1.5), l2 = uniform(rng, 0.5, 1.5) * (k % 2 ? 1 : -1);
        const Vec3 a1 = a0 + l1 * d, b0 = a0 + uniform(rng, -1, 1.5) * d + offset, b1 = b0 + l2 * d;
        // The projections of b0 and b1 on A: the minimisers are s in [lo, hi] clamped to [0, 1].
        const double p0 = (b0 - a0).dot(d) / l1, p1 = (b1 - a0).dot(d) / l1;
        const double expected = std::clamp(std::min(p0, p1), 0.0, 1.0);
        const Eigen::Vector2d st = closestOnSegments(a0, a1, b0, b1);
        EXPECT_NEAR(st[0], expected, 1e-12) << "projections " << p0 << ", " << p1;
        const double along = (a0 + st[0] * (a1 - a0) - b0 - st[1] * (b1 - b0)).norm();
        EXPECT_NEAR(along, std::sqrt(edgeEdgeSquaredDistance(a0, a1, b0, b1)), 1e-15);
    }
}

// ---------------------------------------------------------------------------
// Finite differences

template <int N>
using Stacked = Eigen::Matrix<double, 3 * N, 1>;
template <int N>
using StackedMatrix = Eigen::Matrix<double, 3 * N, 3 * N>;

template <int N>
Stacked<N> stack(const std::array<Vec3, N>& x) {
    Stacked<N> v;
    for (int i = 0; i < N; ++i)
        v.template segment<3>(3 * i) = x[i];
    return v;
}

template <int N>
std::array<Vec3, N> unstack(const Stacked<N>& v) {
    std::array<Vec3, N> x;
    for (int i = 0; i < N; ++i)
        x[i] = v.template segment<3>(3 * i);
    return x;
}

/// Central differences of a scalar function of the stacked positions.
template <int N, class F>
Stacked<N> centralGradient(const F& f, const Stacked<N>& x, double h) {
    Stacked<N> g;
    for (int i = 0; i < 3 * N; ++i) {
        Stacked<N> xp = x, xm = x;
        xp[i] += h;
        xm[i] -= h;
        g[i] = (f(xp) - f(xm)) / (2 * h);
    }
    return g;
}

/// Central differences of a vector function (a gradient): column i is d g / d x_i.
template <int N, class G>
StackedMatrix<N> centralJacobian(const G& g, const Stacked<N>& x, double h) {
    StackedMatrix<N> J;
    for (int i = 0; i < 3 * N; ++i) {
        Stacked<N> xp = x, xm = x;
        xp[i] += h;
        xm[i] -= h;
        J.col(i) = (g(xp) - g(xm)) / (2 * h);
    }
    return J;
}

/// Second central differences of a scalar function (the Hessian from values alone).
template <int N, class F>
StackedMatrix<N> centralHessian(const F& f, const Stacked<N>& x, double h) {
    StackedMatrix<N> H;
    for (int i = 0; i < 3 * N; ++i)
        for (int j = 0; j < 3 * N; ++j) {
            const auto at = [&](double si, double sj) {
                Stacked<N> y = x;
                y[i] += si * h;
                y[j] += sj * h;
                return f(y);
            };
            H(i, j) = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / (4 * h * h);
        }
    return H;
}

/// The max-norm error of `approx` relative to the max norm of `exact`.
template <class A, class B>
double relativeError(const Eigen::MatrixBase<A>& approx, const Eigen::MatrixBase<B>& exact) {
    return (approx - exact).cwiseAbs().maxCoeff() / std::max(exact.cwiseAbs().maxCoeff(), 1e-300);
}

// Steps of 1e-6 on configurations of size ~1: truncation ~1e-12, round-off ~1e-10 (relative), far inside 1e-5.
constexpr double fdStep = 1e-6, fdTolerance = 1e-5;

/// A pair kind as the tests see it: D alone, and D with its derivatives.
template <int N>
struct DistanceFunctions {
    double (*value)(const std::array<Vec3, N>&);
    void (*full)(const std::array<Vec3, N>&, SquaredDistance<N>&, bool);
};

double pointTriangleValue(const std::array<Vec3, 4>& x) {
    return pointTriangleSquaredDistance(x[0], x[1], x[2], x[3]);
}
void pointTriangleFull(const std::array<Vec3, 4>& x, SquaredDistance<4>& out, bool withHessian) {
    pointTriangleSquaredDistance(x[0], x[1], x[2], x[3], out, withHessian);
}
double edgeEdgeValue(const std::array<Vec3, 4>& x) {
    return edgeEdgeSquaredDistance(x[0], x[1], x[2], x[3]);
}
void edgeEdgeFull(const std::array<Vec3, 4>& x, SquaredDistance<4>& out, bool withHessian) {
    edgeEdgeSquaredDistance(x[0], x[1], x[2], x[3], out, withHessian);
}
double pointEdgeValue(const std::array<Vec3, 3>& x) {
    return pointEdgeSquaredDistance(x[0], x[1], x[2]);
}
void pointEdgeFull(const std::array<Vec3, 3>& x, SquaredDistance<3>& out, bool withHessian) {
    pointEdgeSquaredDistance(x[0], x[1], x[2], out, withHessian);
}
double pointPointValue(const std::array<Vec3, 2>& x) {
    return (x[0] - x[1]).squaredNorm(); // no value-only kernel: the definition
}
void pointPointFull(const std::array<Vec3, 2>& x, SquaredDistance<2>& out, bool withHessian) {
    pointPointSquaredDistance(x[0], x[1], out, withHessian);
}

constexpr DistanceFunctions<4> pointTriangle{pointTriangleValue, pointTriangleFull};
constexpr DistanceFunctions<4> edgeEdge{edgeEdgeValue, edgeEdgeFull};
constexpr DistanceFunctions<3> pointEdge{pointEdgeValue, pointEdgeFull};
constexpr DistanceFunctions<2> pointPoint{pointPointValue, pointPointFull};

struct WorstErrors {
    double gradient = 0, hessian = 0;
    void add(double g, double h) {
        gradient = std::max(gradient, g);
        hessian = std::max(hessian, h);
    }
};

/// The gradient against central differences of D, the Hessian against central differences of the gradient.
template <int N>
void checkDistanceDerivatives(const DistanceFunctions<N>& f, const std::type_identity_t<std::array<Vec3, N>>& x,
                              WorstErrors& worst) {
    SquaredDistance<N> exact;
    f.full(x, exact, true);
    EXPECT_NEAR(exact.value, f.value(x), 1e-15 * (1 + exact.value));
    EXPECT_LE((exact.hessian - exact.hessian.transpose()).cwiseAbs().maxCoeff(),
              1e-12 * exact.hessian.cwiseAbs().maxCoeff());
    const auto value = [&](const Stacked<N>& y) {
        return f.value(unstack<N>(y));
    };
    const auto gradient = [&](const Stacked<N>& y) {
        SquaredDistance<N> d;
        f.full(unstack<N>(y), d, false);
        return Stacked<N>(d.gradient);
    };
    const double eg = relativeError(centralGradient<N>(value, stack<N>(x), fdStep), exact.gradient);
    const double eh = relativeError(centralJacobian<N>(gradient, stack<N>(x), fdStep), exact.hessian);
    EXPECT_LT(eg, fdTolerance) << "gradient " << exact.gradient.transpose();
    EXPECT_LT(eh, fdTolerance) << "hessian\n" << exact.hessian;
    worst.add(eg, eh);
}

// ---------------------------------------------------------------------------
// Configurations built inside one region of closest features

struct PointTriangleCase {
    std::array<Vec3, 4> x; ///< (p, a, b, c)
    Region region;
    Vec3 weights;           ///< of the closest point
    double squaredDistance; ///< by construction
    Vec3 direction;         ///< (p - closest) / |p - closest|
};

/// p over the face: its foot has every weight >= 0.1, its height is in [0.2, 1] on either side.
PointTriangleCase pointOverFace(Rng& rng) {
    const auto [a, b, c] = wellShapedTriangle(rng);
    const Vec3 w = interiorWeights(rng, 0.1);
    const Vec3 n = (b - a).cross(c - a).normalized() * (uniform(rng, 0, 1) < 0.5 ? 1 : -1);
    const double height = uniform(rng, 0.2, 1);
    return {{w[0] * a + w[1] * b + w[2] * c + height * n, a, b, c}, Region::Face, w, height * height, n};
}

/// p beyond edge (i, i+1): its foot at a parameter in [0.1, 0.9], its offset perpendicular to the edge within 60
/// degrees of the edge's outward normal in the plane (90 degrees would be the face's boundary).
PointTriangleCase pointBeyondEdge(Rng& rng, int i) {
    const std::array<Vec3, 3> v = wellShapedTriangle(rng);
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const Vec3 e = (v[j] - v[i]).normalized(), n = (v[1] - v[0]).cross(v[2] - v[0]).normalized();
    const Vec3 toK = v[k] - v[i];
    const Vec3 outward = -(toK - toK.dot(e) * e).normalized();
    const double tau = uniform(rng, 0.1, 0.9), angle = uniform(rng, -M_PI / 3, M_PI / 3), length = uniform(rng, 0.2, 1);
    const Vec3 direction = std::cos(angle) * outward + std::sin(angle) * n;
    Vec3 w = Vec3::Zero();
    w[i] = 1 - tau;
    w[j] = tau;
    const Region regions[] = {Region::EdgeAB, Region::EdgeBC, Region::EdgeCA};
    const Vec3 foot = (1 - tau) * v[i] + tau * v[j];
    return {{foot + length * direction, v[0], v[1], v[2]}, regions[i], w, length * length, direction};
}

/// p in vertex i's normal cone: its offset makes an angle over ~107 degrees (cosine < -0.3) with both sides at i.
PointTriangleCase pointBeyondVertex(Rng& rng, int i) {
    const std::array<Vec3, 3> v = wellShapedTriangle(rng);
    const Vec3 s1 = v[(i + 1) % 3] - v[i], s2 = v[(i + 2) % 3] - v[i];
    Vec3 direction;
    do
        direction = randomUnit(rng);
    while (!(cosine(direction, s1) < -0.3 && cosine(direction, s2) < -0.3));
    const double length = uniform(rng, 0.2, 1);
    const Region regions[] = {Region::VertexA, Region::VertexB, Region::VertexC};
    return {{v[i] + length * direction, v[0], v[1], v[2]}, regions[i], Vec3::Unit(i), length * length, direction};
}

PointTriangleCase pointTriangleCase(Rng& rng, Region region) {
    switch (region) {
    case Region::VertexA:
    case Region::VertexB:
    case Region::VertexC:
        return pointBeyondVertex(rng, int(region) - int(Region::VertexA));
    case Region::EdgeAB:
        return pointBeyondEdge(rng, 0);
    case Region::EdgeBC:
        return pointBeyondEdge(rng, 1);
    case Region::EdgeCA:
        return pointBeyondEdge(rng, 2);
    case Region::Face:
        break;
    }
    return pointOverFace(rng);
}

enum class SegmentsRegion { Interior, OneClamped, BothClamped };

const char* segmentsRegionName(SegmentsRegion region) {
    switch (region) {
    case SegmentsRegion::Interior:
        return "interior";
    case SegmentsRegion::OneClamped:
        return "one clamped";
    case SegmentsRegion::BothClamped:
        return "both clamped";
    }
    return "?";
}

struct EdgeEdgeCase {
    std::array<Vec3, 4> x; ///< (a0, a1, b0, b1)
    Eigen::Vector2d st;    ///< of the closest points
    double squaredDistance;
};

/// A segment from its end `end` at `at` leaving in direction u with length l: (a0, a1) with a_end = at.
std::array<Vec3, 2> segmentFrom(const Vec3& at, const Vec3& u, double l, int end) {
    return end == 0 ? std::array<Vec3, 2>{at, at + l * u} : std::array<Vec3, 2>{at + l * u, at};
}

/// Interior: the common perpendicular of two lines at >= ~37 degrees, at parameters in [0.1, 0.9]. One clamped: an
/// end of one segment over the other's interior (offset perpendicular to it), the first leaving at >= ~73 degrees
/// from the offset's reverse (cosine >= 0.3), so D grows inwards. Both clamped: two ends, both segments leaving so.
/// Lengths in [0.5, 1.5], distances in [0.2, 1].
EdgeEdgeCase edgeEdgeCase(Rng& rng, SegmentsRegion region) {
    const double l1 = uniform(rng, 0.5, 1.5), l2 = uniform(rng, 0.5, 1.5), h = uniform(rng, 0.2, 1);
    EdgeEdgeCase out;
    out.squaredDistance = h * h;
    if (region == SegmentsRegion::Interior) {
        const Vec3 d1 = randomUnit(rng), d2 = randomUnitToward(rng, Vec3::UnitX(), -1, d1, 0.8);
        const Vec3 n = d1.cross(d2).normalized(), p = randomPoint(rng), q = p + h * n;
        const double s = uniform(rng, 0.1, 0.9), t = uniform(rng, 0.1, 0.9);
        const Vec3 a0 = p - s * l1 * d1, b0 = q - t * l2 * d2;
        out.x = {a0, a0 + l1 * d1, b0, b0 + l2 * d2};
        out.st = {s, t};
        return out;
    }
    if (region == SegmentsRegion::OneClamped) {
        // Built with the end on A; half the time A and B are swapped.
        const Vec3 d2 = randomUnit(rng), b0 = randomPoint(rng);
        const double t = uniform(rng, 0.1, 0.9);
        const Vec3 offset = h * randomPerpendicular(rng, d2), end = b0 + t * l2 * d2 + offset;
        const Vec3 u = randomUnitToward(rng, offset, 0.3, d2, 0.9);
        const int sEnd = uniform(rng, 0, 1) < 0.5 ? 0 : 1;
        const std::array<Vec3, 2> a = segmentFrom(end, u, l1, sEnd);
        const Vec3 b1 = b0 + l2 * d2;
        if (uniform(rng, 0, 1) < 0.5) {
            out.x = {a[0], a[1], b0, b1};
            out.st = {double(sEnd), t};
        } else {
            out.x = {b0, b1, a[0], a[1]};
            out.st = {t, double(sEnd)};
        }
        return out;
    }
    // r = end_A - end_B; A leaves along +r, B along -r (both at cosine >= 0.3), not parallel to each other.
    const Vec3 r = h * randomUnit(rng), endB = randomPoint(rng), endA = endB + r;
    const Vec3 uA = randomUnitToward(rng, r, 0.3), uB = randomUnitToward(rng, -r, 0.3, uA, 0.9);
    const int sEnd = uniform(rng, 0, 1) < 0.5 ? 0 : 1, tEnd = uniform(rng, 0, 1) < 0.5 ? 0 : 1;
    const std::array<Vec3, 2> a = segmentFrom(endA, uA, l1, sEnd), b = segmentFrom(endB, uB, l2, tEnd);
    out.x = {a[0], a[1], b[0], b[1]};
    out.st = {double(sEnd), double(tEnd)};
    return out;
}

enum class PointEdgeRegion { Interior, VertexA, VertexB };

/// Interior: the foot at a parameter in [0.1, 0.9], offset perpendicular. At a vertex: the offset at cosine < -0.3
/// with the edge leaving it.
std::array<Vec3, 3> pointEdgeCase(Rng& rng, PointEdgeRegion region, double& squaredDistance) {
    const Vec3 a = randomPoint(rng), d = randomUnit(rng);
    const double l = uniform(rng, 0.5, 1.5), h = uniform(rng, 0.2, 1);
    const Vec3 b = a + l * d;
    squaredDistance = h * h;
    switch (region) {
    case PointEdgeRegion::Interior: {
        const double t = uniform(rng, 0.1, 0.9);
        return {a + t * l * d + h * randomPerpendicular(rng, d), a, b};
    }
    case PointEdgeRegion::VertexA:
        return {a + h * randomUnitToward(rng, -d, 0.3), a, b};
    case PointEdgeRegion::VertexB:
        return {b + h * randomUnitToward(rng, d, 0.3), a, b};
    }
    return {};
}

TEST(CollisionKernels, PointTriangleDerivativesMatchFiniteDifferences) {
    Rng rng(301);
    for (int r = 0; r < 7; ++r) {
        const Region region = Region(r);
        WorstErrors worst;
        double worstBlock = 0;
        for (int k = 0; k < 40; ++k) {
            const PointTriangleCase c = pointTriangleCase(rng, region);
            const auto& [p, a, b, cc] = c.x;
            SCOPED_TRACE(::testing::Message() << regionName(region) << ": p " << p.transpose() << " a " << a.transpose()
                                              << " b " << b.transpose() << " c " << cc.transpose());
            // The construction fixes the closest features and the distance.
            const TriangleClosest tc = closestOnTriangle(p, a, b, cc);
            EXPECT_EQ(tc.region, region) << "got " << regionName(tc.region);
            EXPECT_LE((tc.weights - c.weights).norm(), 1e-12) << tc.weights.transpose();
            EXPECT_NEAR(pointTriangleSquaredDistance(p, a, b, cc), c.squaredDistance, 1e-14);
            checkDistanceDerivatives(pointTriangle, c.x, worst);
            // Moving p alone, D is the squared distance to a plane (2 n n^T), a line (2 (I - e e^T)) or a point (2 I).
            SquaredDistance<4> d;
            pointTriangleSquaredDistance(p, a, b, cc, d, true);
            Mat3 expected = 2 * Mat3::Identity();
            if (region == Region::Face)
                expected = 2 * c.direction * c.direction.transpose();
            else if (region == Region::EdgeAB || region == Region::EdgeBC || region == Region::EdgeCA) {
                const Vec3 e = c.direction.cross((b - a).cross(cc - a)).normalized(); // along the edge
                expected = 2 * (Mat3::Identity() - e * e.transpose());
            }
            const double block = (d.hessian.block<3, 3>(0, 0) - expected).cwiseAbs().maxCoeff();
            EXPECT_LT(block, 1e-12) << d.hessian.block<3, 3>(0, 0);
            worstBlock = std::max(worstBlock, block);
        }
        std::printf("point-triangle %-8s worst relative FD error: gradient %.3g, Hessian %.3g; p block %.3g\n",
                    regionName(region), worst.gradient, worst.hessian, worstBlock);
    }
}

TEST(CollisionKernels, EdgeEdgeDerivativesMatchFiniteDifferences) {
    Rng rng(302);
    for (const SegmentsRegion region :
         {SegmentsRegion::Interior, SegmentsRegion::OneClamped, SegmentsRegion::BothClamped}) {
        WorstErrors worst;
        for (int k = 0; k < 60; ++k) {
            const EdgeEdgeCase c = edgeEdgeCase(rng, region);
            const auto& [a0, a1, b0, b1] = c.x;
            SCOPED_TRACE(::testing::Message()
                         << segmentsRegionName(region) << ": a0 " << a0.transpose() << " a1 " << a1.transpose()
                         << " b0 " << b0.transpose() << " b1 " << b1.transpose());
            EXPECT_LE((closestOnSegments(a0, a1, b0, b1) - c.st).norm(), 1e-12);
            EXPECT_NEAR(edgeEdgeSquaredDistance(a0, a1, b0, b1), c.squaredDistance, 1e-14);
            checkDistanceDerivatives(edgeEdge, c.x, worst);
        }
        std::printf("edge-edge %-12s worst relative FD error: gradient %.3g, Hessian %.3g\n",
                    segmentsRegionName(region), worst.gradient, worst.hessian);
    }
}

TEST(CollisionKernels, PointEdgeAndPointPointDerivativesMatchFiniteDifferences) {
    Rng rng(303);
    const char* names[] = {"interior", "vertex A", "vertex B"};
    for (int r = 0; r < 3; ++r) {
        WorstErrors worst;
        for (int k = 0; k < 60; ++k) {
            double expected = 0;
            const std::array<Vec3, 3> x = pointEdgeCase(rng, PointEdgeRegion(r), expected);
            SCOPED_TRACE(::testing::Message() << names[r] << ": p " << x[0].transpose() << " a " << x[1].transpose()
                                              << " b " << x[2].transpose());
            EXPECT_NEAR(pointEdgeSquaredDistance(x[0], x[1], x[2]), expected, 1e-14);
            checkDistanceDerivatives(pointEdge, x, worst);
        }
        std::printf("point-edge %-8s worst relative FD error: gradient %.3g, Hessian %.3g\n", names[r], worst.gradient,
                    worst.hessian);
    }
    WorstErrors worst;
    for (int k = 0; k < 60; ++k)
        checkDistanceDerivatives(pointPoint, {randomPoint(rng), randomPoint(rng)}, worst);
    std::printf("point-point worst relative FD error: gradient %.3g, Hessian %.3g\n", worst.gradient, worst.hessian);
}

// ---------------------------------------------------------------------------
// The log-penalty

constexpr double penaltyStiffness = 200, penaltyDistance = 0.05; // N/m, m

TEST(LogPenalty, VanishesC1AtTheContactDistance) {
    const double k = penaltyStiffness, dc = penaltyDistance;
    const LogPenalty phi(k, dc);
    EXPECT_EQ(phi.stiffness(), k);
    EXPECT_EQ(phi.contactDistance(), dc);
    EXPECT_EQ(phi.energy(dc), 0);
    EXPECT_EQ(phi.energy(2 * dc), 0);
    EXPECT_EQ(phi.derivative(dc), 0);
    EXPECT_EQ(phi.derivative(2 * dc), 0);
    EXPECT_EQ(phi.secondDerivative(dc), 0);
    // Just inside: phi ~ k (dc - d)^2 / 2, phi' ~ -k (dc - d) (continuous), phi'' ~ k (the jump the header names).
    for (const double eps : {1e-3, 1e-4, 1e-5}) {
        const double d = dc * (1 - eps), gap = dc - d;
        EXPECT_NEAR(phi.energy(d), 0.5 * k * gap * gap, k * gap * gap * (eps + 1e-9));
        EXPECT_NEAR(phi.derivative(d), -k * gap, 2 * k * gap * eps);
        EXPECT_NEAR(phi.secondDerivative(d), k, 3 * k * eps);
    }
}

TEST(LogPenalty, IsABarrierAtZero) {
    const double k = penaltyStiffness, dc = penaltyDistance;
    const LogPenalty phi(k, dc);
    for (const double d : {0.0, -0.0, -1e-300, -1e-3, -1.0})
        EXPECT_EQ(phi.energy(d), inf) << d;
    // Finite but growing as -k dc^2 ln(d/dc) on the way there.
    EXPECT_TRUE(std::isfinite(phi.energy(1e-300)));
    EXPECT_GT(phi.energy(1e-9 * dc), phi.energy(1e-6 * dc));
    EXPECT_NEAR(phi.energy(1e-12 * dc) / (-k * dc * dc * std::log(1e-12)), 1, 0.05);
}

TEST(LogPenalty, DerivativesMatchTheHeaderAndFiniteDifferences) {
    const double k = penaltyStiffness, dc = penaltyDistance;
    const LogPenalty phi(k, dc);
    double worstFirst = 0, worstSecond = 0, worstForce = 0;
    for (int i = 1; i < 100; ++i) {
        const double d = dc * std::pow(10.0, -3.0 * i / 100.0) * (1 - 1e-3); // (1e-3 dc, dc), log-spaced
        const double h = 1e-6 * d;
        const double fd1 = (phi.energy(d + h) - phi.energy(d - h)) / (2 * h);
        const double fd2 = (phi.derivative(d + h) - phi.derivative(d - h)) / (2 * h);
        const double e1 = std::abs(fd1 - phi.derivative(d)) / std::abs(phi.derivative(d));
        const double e2 = std::abs(fd2 - phi.secondDerivative(d)) / phi.secondDerivative(d);
        // The force: -phi'(d) = k (dc - d) dc / d; and phi'' = k dc^2 / d^2.
        const double force = k * (dc - d) * dc / d;
        const double ef = std::abs(-phi.derivative(d) - force) / force;
        EXPECT_LT(e1, 1e-6) << d;
        EXPECT_LT(e2, 1e-6) << d;
        EXPECT_LT(ef, 1e-12) << d;
        EXPECT_NEAR(phi.secondDerivative(d), k * dc * dc / (d * d), 1e-13 * phi.secondDerivative(d)) << d;
        worstFirst = std::max(worstFirst, e1);
        worstSecond = std::max(worstSecond, e2);
        worstForce = std::max(worstForce, ef);
    }
    std::printf("LogPenalty: worst relative FD error phi' %.3g, phi'' %.3g; force formula %.3g\n", worstFirst,
                worstSecond, worstForce);
}

/// phi(d) is the work of the force from d to dc: Simpson's rule on the force k (dc - s) dc / s in u = ln s (where the
/// integrand, k dc (dc - e^u), is smooth).
TEST(LogPenalty, EnergyIsTheWorkOfTheForce) {
    const double k = penaltyStiffness, dc = penaltyDistance;
    const LogPenalty phi(k, dc);
    double worst = 0;
    for (const double d : {1e-4 * dc, 1e-2 * dc, 0.3 * dc, 0.9 * dc, 0.999 * dc}) {
        const int n = 2000;
        const double u0 = std::log(d), u1 = std::log(dc), h = (u1 - u0) / n;
        double sum = 0;
        for (int i = 0; i <= n; ++i) {
            const double weight = i == 0 || i == n ? 1 : i % 2 ? 4 : 2;
            sum += weight * k * dc * (dc - std::exp(u0 + i * h));
        }
        const double work = sum * h / 3;
        const double error = std::abs(work - phi.energy(d)) / phi.energy(d);
        EXPECT_LT(error, 1e-9) << d;
        worst = std::max(worst, error);
    }
    std::printf("LogPenalty: worst relative error against the work of the force %.3g\n", worst);
}

// ---------------------------------------------------------------------------
// The pair potential

/// pairPotential at x (gap in [0.2, 0.8] dc, dc set from the gap): the gap and energy, the gradient against central
/// differences of the energy, the Hessian against central differences of the gradient and second differences of the
/// energy.
template <int N>
void checkPairPotential(const DistanceFunctions<N>& f, const std::type_identity_t<std::array<Vec3, N>>& x,
                        double thicknessFraction, Rng& rng, WorstErrors& worst, double& worstSecondDifferences) {
    SquaredDistance<N> distance;
    f.full(x, distance, true);
    const double s = std::sqrt(distance.value), thickness = thicknessFraction * s, gap = s - thickness;
    const LogPenalty phi(100, gap / uniform(rng, 0.2, 0.8));
    PairTerm<N> term;
    ASSERT_TRUE(pairPotential(phi, distance, thickness, true, term));
    EXPECT_NEAR(term.gap, gap, 1e-15);
    EXPECT_EQ(term.energy, phi.energy(term.gap));

    const auto energy = [&](const Stacked<N>& y) {
        return phi.energy(std::sqrt(f.value(unstack<N>(y))) - thickness);
    };
    const auto gradient = [&](const Stacked<N>& y) {
        SquaredDistance<N> d;
        f.full(unstack<N>(y), d, false);
        PairTerm<N> t;
        pairPotential(phi, d, thickness, false, t);
        return Stacked<N>(t.gradient);
    };
    const double eg = relativeError(centralGradient<N>(energy, stack<N>(x), fdStep), term.gradient);
    const double eh = relativeError(centralJacobian<N>(gradient, stack<N>(x), fdStep), term.hessian);
    // Values alone need a larger step (round-off / h^2): 1e-4 gives ~1e-7.
    const double eh2 = relativeError(centralHessian<N>(energy, stack<N>(x), 1e-4), term.hessian);
    EXPECT_LT(eg, fdTolerance);
    EXPECT_LT(eh, fdTolerance);
    EXPECT_LT(eh2, 1e-4);
    worst.add(eg, eh);
    worstSecondDifferences = std::max(worstSecondDifferences, eh2);
}

TEST(PairPotential, DerivativesMatchFiniteDifferencesOfTheEnergy) {
    Rng rng(401);
    for (const double thicknessFraction : {0.0, 0.4}) {
        WorstErrors pt, ee;
        double pt2 = 0, ee2 = 0;
        for (int r = 0; r < 7; ++r)
            for (int i = 0; i < 10; ++i) {
                const PointTriangleCase c = pointTriangleCase(rng, Region(r));
                SCOPED_TRACE(::testing::Message() << "point-triangle " << regionName(Region(r)) << " thickness "
                                                  << thicknessFraction << " x " << stack<4>(c.x).transpose());
                checkPairPotential(pointTriangle, c.x, thicknessFraction, rng, pt, pt2);
            }
        for (const SegmentsRegion region :
             {SegmentsRegion::Interior, SegmentsRegion::OneClamped, SegmentsRegion::BothClamped})
            for (int i = 0; i < 20; ++i) {
                const EdgeEdgeCase c = edgeEdgeCase(rng, region);
                SCOPED_TRACE(::testing::Message() << "edge-edge " << segmentsRegionName(region) << " thickness "
                                                  << thicknessFraction << " x " << stack<4>(c.x).transpose());
                checkPairPotential(edgeEdge, c.x, thicknessFraction, rng, ee, ee2);
            }
        std::printf("pairPotential, thickness %.1f sqrt(D): point-triangle gradient %.3g, Hessian %.3g (second "
                    "differences %.3g); edge-edge gradient %.3g, Hessian %.3g (%.3g)\n",
                    thicknessFraction, pt.gradient, pt.hessian, pt2, ee.gradient, ee.hessian, ee2);
    }
}

TEST(PairPotential, OutOfContactAndTouchingGiveNoTerm) {
    SquaredDistance<2> distance;
    pointPointSquaredDistance(Vec3(0, 0, 0), Vec3(0.3, 0.4, 0), distance, true); // 0.5 apart
    const LogPenalty phi(100, 0.1);
    PairTerm<2> term;
    EXPECT_FALSE(pairPotential(phi, distance, 0.35, true, term)); // gap 0.15 > dc
    EXPECT_NEAR(term.gap, 0.15, 1e-15);
    EXPECT_EQ(term.energy, 0);
    EXPECT_FALSE(pairPotential(phi, distance, 0.39, true, term)); // gap 0.11 > dc
    EXPECT_EQ(term.energy, 0);
    EXPECT_FALSE(pairPotential(phi, distance, 0.6, true, term)); // gap -0.1: inside the thickness
    EXPECT_NEAR(term.gap, -0.1, 1e-15);
    EXPECT_EQ(term.energy, inf);
    EXPECT_TRUE(pairPotential(phi, distance, 0.45, true, term)); // gap 0.05
}

// ---------------------------------------------------------------------------
// Additive CCD

template <int N>
struct Motion {
    std::array<Vec3, N> x, dx;
    std::array<Vec3, N> at(double t) const {
        std::array<Vec3, N> y;
        for (int i = 0; i < N; ++i)
            y[i] = x[i] + t * dx[i];
        return y;
    }
};

/// The motion that is at `atCross` at time tCross with displacements dx.
template <int N>
Motion<N> motionThrough(const std::array<Vec3, N>& atCross, const std::array<Vec3, N>& dx, double tCross) {
    Motion<N> m{atCross, dx};
    for (int i = 0; i < N; ++i)
        m.x[i] -= tCross * dx[i];
    return m;
}

template <int N>
struct CcdKind {
    const char* name;
    double (*squaredDistance)(const std::array<Vec3, N>&);
    double (*impact)(const std::array<Vec3, N>&, const std::array<Vec3, N>&, double, double, const CcdSettings&);
};

constexpr CcdKind<4> pointTriangleCcd{"point-triangle", pointTriangleValue, pointTriangleImpact};
constexpr CcdKind<4> edgeEdgeCcd{"edge-edge", edgeEdgeValue, edgeEdgeImpact};
constexpr CcdKind<3> pointEdgeCcd{"point-edge", pointEdgeValue, pointEdgeImpact};
constexpr CcdKind<2> pointPointCcd{"point-point", pointPointValue, pointPointImpact};

constexpr int gapSamples = 2000;

/// The gap along the motion, from the distance kernels (checked against brute force above).
template <int N>
double gapAt(const CcdKind<N>& kind, const Motion<N>& m, double thickness, double t) {
    return std::sqrt(kind.squaredDistance(m.at(t))) - thickness;
}

/// The smallest gap at gapSamples + 1 even times of [t0, t1], and the first sampled time it is <= 0 (inf if none).
template <int N>
double sampledMinGap(const CcdKind<N>& kind, const Motion<N>& m, double thickness, double t0, double t1,
                     double* firstContact = nullptr) {
    double lowest = inf;
    if (firstContact)
        *firstContact = inf;
    for (int i = 0; i <= gapSamples; ++i) {
        const double t = t0 + (t1 - t0) * i / gapSamples;
        const double gap = gapAt(kind, m, thickness, t);
        if (firstContact && gap <= 0 && *firstContact == inf)
            *firstContact = t;
        lowest = std::min(lowest, gap);
    }
    return lowest;
}

struct CcdTally {
    int cases = 0, stopped = 0, reachedEnd = 0, touching = 0;
    double worstSafety = inf; ///< min over stopped cases of (min sampled gap on [0, t]) / gap(0)
};

/// The impact time of one motion against its contract: (a) t in [0, tMax]; (b) the gap sampled on [0, t] stays > 0;
/// a stop keeps at least 0.1 keep of the starting gap and happens only once the gap fell below keep of it; (c) t before
/// any sampled contact and before `tCross` (a crossing known by construction; inf if none); (d) a motion whose sampled
/// gap never falls below twice the stopping fraction goes all the way.
template <int N>
double checkImpact(const CcdKind<N>& kind, const Motion<N>& m, double thickness, double tMax, CcdTally& tally,
                   double tCross = inf, const CcdSettings& settings = {}) {
    SCOPED_TRACE(::testing::Message() << kind.name << " x " << stack<N>(m.x).transpose() << " dx "
                                      << stack<N>(m.dx).transpose() << " thickness " << thickness);
    const double t = kind.impact(m.x, m.dx, thickness, tMax, settings);
    ++tally.cases;
    EXPECT_GE(t, 0);
    EXPECT_LE(t, tMax);
    const double gap0 = gapAt(kind, m, thickness, 0);
    if (!(gap0 > 0)) {
        ++tally.touching;
        EXPECT_EQ(t, 0);
        return t;
    }
    const double safety = sampledMinGap(kind, m, thickness, 0, t);
    EXPECT_GT(safety, 0) << "the gap closes before t = " << t;
    double firstContact;
    const double lowest = sampledMinGap(kind, m, thickness, 0, tMax, &firstContact);
    EXPECT_LT(t, std::min(firstContact, tCross)) << "first sampled contact " << firstContact << ", crossing " << tCross;
    if (t < tMax) {
        ++tally.stopped;
        tally.worstSafety = std::min(tally.worstSafety, safety / gap0);
        const double gapT = gapAt(kind, m, thickness, t);
        // Relative slack 1e-9: a head-on approach lands exactly on both bounds (0.1 and 0.01 of gap(0) for keep 0.1),
        // and the kernel measures the gap with the mean displacement removed, so it rounds differently.
        EXPECT_GE(gapT, 0.1 * settings.keep * gap0 * (1 - 1e-9));
        EXPECT_LT(gapT, settings.keep * gap0 * (1 + 1e-9)) << "stopped with the gap still above keep * gap(0)";
    } else {
        ++tally.reachedEnd;
    }
    // Between samples the gap can dip by at most (relative speed) x (half the spacing); the relative speed of any two
    // points is at most twice the largest displacement.
    double largest = 0;
    for (const Vec3& d : m.dx)
        largest = std::max(largest, d.norm());
    const double slack = 2 * largest * tMax / gapSamples / 2;
    if (lowest - slack > 2 * settings.keep * gap0) {
        EXPECT_EQ(t, tMax) << "stopped though the gap stays above " << lowest / gap0 << " gap(0)";
    }
    return t;
}

template <int N>
void printTally(const CcdKind<N>& kind, const char* what, const CcdTally& tally) {
    std::printf("%-14s %-10s %4d motions: %4d stopped, %4d to t_max, %3d touching; worst min gap on [0, t] %.3g "
                "gap(0)\n",
                kind.name, what, tally.cases, tally.stopped, tally.reachedEnd, tally.touching, tally.worstSafety);
}

/// Random positions in the unit box and displacements up to 2 (many pass through or near each other).
template <int N>
Motion<N> randomMotion(Rng& rng) {
    Motion<N> m;
    for (int i = 0; i < N; ++i) {
        m.x[i] = randomPoint(rng);
        m.dx[i] = randomPoint(rng, 2);
    }
    return m;
}

TEST(AdditiveCcd, RandomMotionsStaySafe) {
    Rng rng(501);
    for (const double thickness : {0.0, 0.02}) {
        CcdTally pt, ee, pe, pp;
        for (int k = 0; k < 300; ++k) {
            checkImpact(pointTriangleCcd, randomMotion<4>(rng), thickness, 1, pt);
            checkImpact(edgeEdgeCcd, randomMotion<4>(rng), thickness, 1, ee);
            checkImpact(pointEdgeCcd, randomMotion<3>(rng), thickness, 1, pe);
            checkImpact(pointPointCcd, randomMotion<2>(rng), thickness, 1, pp);
        }
        const char* what = thickness > 0 ? "random+th" : "random";
        printTally(pointTriangleCcd, what, pt);
        printTally(edgeEdgeCcd, what, ee);
        printTally(pointEdgeCcd, what, pe);
        printTally(pointPointCcd, what, pp);
    }
}

/// Motions through a crossing at tCross in [0.1, 0.9], built at the crossing and moved back: the point through the
/// triangle's interior, the edges through each other's interiors, the point through the edge, the points through
/// each other. Half of them with rigidly translating primitives, where the side (the sign of the triple product)
/// provably changes at tCross; the other half with every vertex moving on its own.
TEST(AdditiveCcd, CrossingMotionsStopBeforeTheCrossing) {
    Rng rng(502);
    for (const double thickness : {0.0, 0.02}) {
        CcdTally pt, ee, pe, pp;
        for (int k = 0; k < 150; ++k) {
            const double tCross = uniform(rng, 0.1, 0.9);
            const bool rigid = k % 2 == 0;
            // Each primitive's displacement: a common one plus, unless rigid, one per vertex.
            const auto displacement = [&](const Vec3& common) -> Vec3 {
                return rigid ? common : Vec3(common + randomPoint(rng, 0.3));
            };
            {
                const auto [a, b, c] = wellShapedTriangle(rng);
                const Vec3 n = (b - a).cross(c - a).normalized(), w = interiorWeights(rng, 0.1);
                const Vec3 triangleMotion = randomPoint(rng, 0.5);
                // The point crosses the plane at a normal speed of at least 1 relative to the triangle.
                const Vec3 drift = randomPoint(rng, 0.5);
                const double normalSpeed = uniform(rng, 1, 3), side = uniform(rng, 0, 1) < 0.5 ? 1 : -1;
                const Vec3 pointMotion = triangleMotion + drift + side * normalSpeed * n;
                const Motion<4> m = motionThrough<4>({w[0] * a + w[1] * b + w[2] * c, a, b, c},
                                                     {pointMotion, displacement(triangleMotion),
                                                      displacement(triangleMotion), displacement(triangleMotion)},
                                                     tCross);
                if (rigid) {
                    const auto side = [&](double t) {
                        const auto y = m.at(t);
                        return (y[2] - y[1]).cross(y[3] - y[1]).dot(y[0] - y[1]);
                    };
                    EXPECT_LT(side(0) * side(1), 0) << "the construction does not cross";
                }
                checkImpact(pointTriangleCcd, m, thickness, 1, pt, tCross);
            }
            {
                const Vec3 x = randomPoint(rng), d1 = randomUnit(rng), d2 = randomUnitToward(rng, d1, -1, d1, 0.9);
                const double s = uniform(rng, 0.1, 0.9), t = uniform(rng, 0.1, 0.9), l1 = uniform(rng, 0.5, 1.5),
                             l2 = uniform(rng, 0.5, 1.5);
                const Vec3 a0 = x - s * l1 * d1, b0 = x - t * l2 * d2, n = d1.cross(d2).normalized();
                const Vec3 motionA = randomPoint(rng, 0.5), drift = randomPoint(rng, 0.5);
                const Vec3 motionB = motionA + drift + uniform(rng, 1, 3) * n;
                const Motion<4> m = motionThrough<4>(
                    {a0, a0 + l1 * d1, b0, b0 + l2 * d2},
                    {displacement(motionA), displacement(motionA), displacement(motionB), displacement(motionB)},
                    tCross);
                if (rigid) {
                    const auto side = [&](double t) {
                        const auto y = m.at(t);
                        return (y[1] - y[0]).cross(y[3] - y[2]).dot(y[2] - y[0]);
                    };
                    EXPECT_LT(side(0) * side(1), 0) << "the construction does not cross";
                }
                checkImpact(edgeEdgeCcd, m, thickness, 1, ee, tCross);
            }
            {
                const Vec3 a = randomPoint(rng), d = randomUnit(rng);
                const double l = uniform(rng, 0.5, 1.5), tau = uniform(rng, 0.1, 0.9);
                const Vec3 edgeMotion = randomPoint(rng, 0.5);
                const double speed = uniform(rng, 1, 3);
                const Vec3 pointMotion = edgeMotion + speed * randomPerpendicular(rng, d);
                const Motion<3> m =
                    motionThrough<3>({a + tau * l * d, a, a + l * d},
                                     {pointMotion, displacement(edgeMotion), displacement(edgeMotion)}, tCross);
                checkImpact(pointEdgeCcd, m, thickness, 1, pe, tCross);
            }
            {
                const Vec3 x = randomPoint(rng), dq = randomPoint(rng, 0.5);
                const double speed = uniform(rng, 1, 3);
                const Motion<2> m = motionThrough<2>({x, x}, {dq + speed * randomUnit(rng), dq}, tCross);
                checkImpact(pointPointCcd, m, thickness, 1, pp, tCross);
            }
        }
        const char* what = thickness > 0 ? "cross+th" : "crossing";
        printTally(pointTriangleCcd, what, pt);
        printTally(edgeEdgeCcd, what, ee);
        printTally(pointEdgeCcd, what, pe);
        printTally(pointPointCcd, what, pp);
        // Every crossing motion must stop.
        EXPECT_EQ(pt.reachedEnd + ee.reachedEnd + pe.reachedEnd + pp.reachedEnd, 0);
    }
}

/// Pairs 10 apart moving by at most ~3.5 each, and a point sliding parallel over a triangle: t_max exactly.
TEST(AdditiveCcd, FarApartMotionsGoAllTheWay) {
    Rng rng(503);
    const Vec3 apart(10, 0, 0);
    CcdTally pt, ee, pe, pp;
    for (int k = 0; k < 100; ++k) {
        Motion<4> m4 = randomMotion<4>(rng);
        m4.x[0] += apart;
        EXPECT_EQ(checkImpact(pointTriangleCcd, m4, 0.02, 1, pt), 1);
        m4 = randomMotion<4>(rng);
        m4.x[0] += apart;
        m4.x[1] += apart;
        EXPECT_EQ(checkImpact(edgeEdgeCcd, m4, 0.02, 1, ee), 1);
        Motion<3> m3 = randomMotion<3>(rng);
        m3.x[0] += apart;
        EXPECT_EQ(checkImpact(pointEdgeCcd, m3, 0.02, 1, pe), 1);
        Motion<2> m2 = randomMotion<2>(rng);
        m2.x[0] += apart;
        EXPECT_EQ(checkImpact(pointPointCcd, m2, 0.02, 1, pp), 1);
    }
    const Motion<4> slide{{Vec3(0.2, 0.2, 0.3), Vec3(-5, -5, 0), Vec3(5, -5, 0), Vec3(0, 5, 0)},
                          {Vec3(1, 0.5, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}};
    EXPECT_EQ(checkImpact(pointTriangleCcd, slide, 0, 2.5, pt), 2.5);
}

/// One step through a sliver while both ends are far from it (a discrete check at the ends sees nothing): the point
/// through a triangle 0.01 wide, a short edge through another, a point through a short edge, two points through each
/// other, all at t = 0.5 and 1 away at both ends.
TEST(AdditiveCcd, TunnellingIsCaught) {
    CcdTally tally;
    const Motion<4> pt{{Vec3(0.5, 0.004, 1), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 0.01, 0)},
                       {Vec3(0, 0, -2), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}};
    const Motion<4> ee{{Vec3(0.3, -0.005, 1), Vec3(0.3, 0.005, 1), Vec3(0, 0, 0), Vec3(1, 0, 0)},
                       {Vec3(0, 0, -2), Vec3(0, 0, -2), Vec3::Zero(), Vec3::Zero()}};
    const Motion<3> pe{{Vec3(0, 0, 1), Vec3(-0.005, 0, 0), Vec3(0.005, 0, 0)},
                       {Vec3(0, 0, -2), Vec3::Zero(), Vec3::Zero()}};
    const Motion<2> pp{{Vec3(0, 0, 1), Vec3(0, 0, -1)}, {Vec3(0, 0, -2), Vec3(0, 0, 2)}};
    EXPECT_NEAR(gapAt(pointTriangleCcd, pt, 0, 0), 1, 1e-15);
    EXPECT_NEAR(gapAt(pointTriangleCcd, pt, 0, 1), 1, 1e-15);
    EXPECT_NEAR(gapAt(edgeEdgeCcd, ee, 0, 1), 1, 1e-15);
    EXPECT_NEAR(gapAt(pointEdgeCcd, pe, 0, 1), 1, 1e-15);
    EXPECT_NEAR(gapAt(pointPointCcd, pp, 0, 1), 2, 1e-15);
    for (const double thickness : {0.0, 1e-3}) {
        EXPECT_LT(checkImpact(pointTriangleCcd, pt, thickness, 1, tally, 0.5), 0.5);
        EXPECT_LT(checkImpact(edgeEdgeCcd, ee, thickness, 1, tally, 0.5), 0.5);
        EXPECT_LT(checkImpact(pointEdgeCcd, pe, thickness, 1, tally, 0.5), 0.5);
        EXPECT_LT(checkImpact(pointPointCcd, pp, thickness, 1, tally, 0.5), 0.5);
    }
    std::printf("tunnelling: worst min gap on [0, t] %.3g gap(0)\n", tally.worstSafety);
}

/// A point dropping straight through the face of a sliver (a = 0, b = (1, 0, 0), c = (0.7, 1e-9, 0)), its foot
/// halfway across the sliver's width at x in [0.71, 0.99]: from z = 0.05 at speed 0.1 it crosses at t = 0.5
/// exactly, whatever the kernels' distances say.
TEST(AdditiveCcd, PointThroughASliverStopsBeforeTheCrossing) {
    const double h = 1e-9;
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0.7, h, 0);
    const std::array<Vec3, 4> dx{Vec3(0, 0, -0.1), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    int crossed = 0;
    for (int i = 0; i <= 300; ++i) {
        const double x = 0.71 + 0.28 * i / 300;
        const Vec3 p(x, 0.5 * h * (1 - x) / 0.3, 0.05); // half the sliver's width at x
        const double t = pointTriangleImpact({p, a, b, c}, dx, 0, 1);
        if (t >= 0.5 && crossed++ == 0)
            ADD_FAILURE() << std::setprecision(17) << "p " << p.transpose() << " passes through the face at t = 0.5 "
                          << "but CCD returns t = " << t << "; the kernel puts p at distance "
                          << std::sqrt(pointTriangleSquaredDistance(p, a, b, c)) << " (exactly 0.05)";
    }
    EXPECT_EQ(crossed, 0) << "motions through the sliver that CCD let through, of 301";
}

/// No motion, or a common translation of the whole pair (which changes no distance, however large): t_max.
TEST(AdditiveCcd, ZeroMotionAndCommonTranslationGoAllTheWay) {
    const std::array<Vec3, 4> triangle{Vec3(0.2, 0.2, 1e-3), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    const std::array<Vec3, 4> edges{Vec3(0.5, -1, 1e-3), Vec3(0.5, 1, 1e-3), Vec3(0, 0, 0), Vec3(1, 0, 0)};
    const Vec3 shift(10, -30, 20);
    std::array<Vec3, 4> zero4, shift4;
    zero4.fill(Vec3::Zero());
    shift4.fill(shift);
    EXPECT_EQ(pointTriangleImpact(triangle, zero4, 0, 0.7), 0.7);
    EXPECT_EQ(pointTriangleImpact(triangle, shift4, 0, 0.7), 0.7);
    EXPECT_EQ(edgeEdgeImpact(edges, zero4, 0, 0.7), 0.7);
    EXPECT_EQ(edgeEdgeImpact(edges, shift4, 0, 0.7), 0.7);
    EXPECT_EQ(pointEdgeImpact({Vec3(0.5, 0, 1e-3), Vec3(0, 0, 0), Vec3(1, 0, 0)},
                              {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}, 0, 0.7),
              0.7);
    EXPECT_EQ(pointEdgeImpact({Vec3(0.5, 0, 1e-3), Vec3(0, 0, 0), Vec3(1, 0, 0)}, {shift, shift, shift}, 0, 0.7), 0.7);
    EXPECT_EQ(pointPointImpact({Vec3(0, 0, 1e-3), Vec3(0, 0, 0)}, {Vec3::Zero(), Vec3::Zero()}, 0, 0.7), 0.7);
    EXPECT_EQ(pointPointImpact({Vec3(0, 0, 1e-3), Vec3(0, 0, 0)}, {shift, shift}, 0, 0.7), 0.7);
}

/// A pair already in contact (distance exactly 0, or within the thickness) cannot move at all, whichever way it goes.
/// (Exact contact: a point at (0.2, 0.2, 0) on the face gets D ~ 1.5e-33 from rounded weights, a positive gap.)
TEST(AdditiveCcd, AlreadyTouchingReturnsZero) {
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    const std::array<Vec3, 4> atVertex{a, a, b, c}, onEdge{Vec3(0.5, 0, 0), a, b, c},
        nearFace{Vec3(0.2, 0.2, 0.01), a, b, c};
    const std::array<Vec3, 4> crossingEdges{Vec3(0.5, -1, 0), Vec3(0.5, 1, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)};
    const std::array<Vec3, 4> away{Vec3(0, 0, 1), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    ASSERT_EQ(pointTriangleSquaredDistance(onEdge[0], a, b, c), 0);
    EXPECT_EQ(pointTriangleImpact(atVertex, away, 0, 1), 0);
    EXPECT_EQ(pointTriangleImpact(onEdge, away, 0, 1), 0);
    EXPECT_EQ(pointTriangleImpact(nearFace, away, 0.02, 1), 0);
    ASSERT_EQ(edgeEdgeSquaredDistance(crossingEdges[0], crossingEdges[1], crossingEdges[2], crossingEdges[3]), 0);
    EXPECT_EQ(edgeEdgeImpact(crossingEdges, away, 0, 1), 0);
    EXPECT_EQ(pointEdgeImpact({Vec3(0.5, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)},
                              {Vec3(0, 0, 1), Vec3::Zero(), Vec3::Zero()}, 0, 1),
              0);
    EXPECT_EQ(pointEdgeImpact({Vec3(0.5, 0, 0.01), Vec3(0, 0, 0), Vec3(1, 0, 0)},
                              {Vec3(0, 0, 1), Vec3::Zero(), Vec3::Zero()}, 0.02, 1),
              0);
    EXPECT_EQ(pointPointImpact({Vec3(0, 0, 0), Vec3(0, 0, 0)}, {Vec3(0, 0, 1), Vec3::Zero()}, 0, 1), 0);
    EXPECT_EQ(pointPointImpact({Vec3(0, 0, 0.01), Vec3(0, 0, 0)}, {Vec3(0, 0, 1), Vec3::Zero()}, 0.02, 1), 0);
}

/// A larger stopping fraction: stops sooner, still keeping 0.1 keep of the gap.
TEST(AdditiveCcd, KeepSettingIsHonoured) {
    Rng rng(504);
    CcdSettings settings;
    settings.keep = 0.5;
    CcdTally tally;
    for (int k = 0; k < 200; ++k)
        checkImpact(pointTriangleCcd, randomMotion<4>(rng), 0.01, 1, tally, inf, settings);
    printTally(pointTriangleCcd, "keep 0.5", tally);
}

} // namespace
} // namespace flexgraph::collision
