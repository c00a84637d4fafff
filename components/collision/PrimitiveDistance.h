#pragma once
/// Distances between the primitives of contact: point-triangle, edge-edge,
/// point-edge and point-point, as functions of their stacked vertex
/// positions x = (x_0, ..., x_(N-1)) (m).
///
/// Each pair's squared distance is D(x) = min over w of |r(x, w)|^2, with
/// r = sum_i c_i(w) x_i the vector between the two closest points and w the
/// free barycentric parameters of the closest features (none for two
/// vertices, one on an edge, two inside a triangle or for two edge
/// interiors). At the minimiser dD/dw = 0, so (envelope theorem)
///     dD/dx_i  = 2 c_i r
///     d2D/dx2  = D_xx - D_xw D_ww^-1 D_wx
/// where D_xx = 2 c c^T (x) I3, D_ww = 2 u^T u with u_j = dr/dw_j, and
/// D_xw has the blocks 2 (e_ij r + c_i u_j), e_ij = dc_i/dw_j. D is C1
/// everywhere and smooth inside each region of closest features; its
/// Hessian jumps where the closest features change (as a point passes from
/// over a face to over an edge), and is exact elsewhere.
///
/// The squared distance is used, not the distance, so that D is smooth at
/// contact (the distance's gradient is undefined at 0); contact potentials
/// (ContactPotential.h) take the square root where d > 0.

#include <array>

#include <Eigen/Core>

#include "framework/math/Types.h"

namespace flexgraph::collision {

/// D, dD/dx and (when asked) d2D/dx2 of a pair of N vertices.
template <int N>
struct SquaredDistance {
    double value = 0;
    Eigen::Matrix<double, 3 * N, 1> gradient;
    Eigen::Matrix<double, 3 * N, 3 * N> hessian;
};

/// Where the closest point of a triangle (a, b, c) to a point lies.
struct TriangleClosest {
    enum class Region { VertexA, VertexB, VertexC, EdgeAB, EdgeBC, EdgeCA, Face };
    Region region = Region::Face;
    Vec3 weights = Vec3::Zero(); ///< barycentric (u, v, w): closest = u a + v b + w c
    Vec3 point = Vec3::Zero();
};

/// The closest point of triangle (a, b, c) to p, by Voronoi regions
/// (vertices, then edges, else the face). A degenerate triangle gives the
/// closest point of its edges.
TriangleClosest closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// The parameters (s, t) of the closest points a0 + s (a1 - a0) and
/// b0 + t (b1 - b0) of two segments, each in [0, 1]; parallel segments get
/// the pair with the smallest s.
Eigen::Vector2d closestOnSegments(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1);

/// x = (p, a, b, c).
double pointTriangleSquaredDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
void pointTriangleSquaredDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, SquaredDistance<4>& out,
                                  bool withHessian);

/// x = (a0, a1, b0, b1).
double edgeEdgeSquaredDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1);
void edgeEdgeSquaredDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1, SquaredDistance<4>& out,
                             bool withHessian);

/// x = (p, a, b).
double pointEdgeSquaredDistance(const Vec3& p, const Vec3& a, const Vec3& b);
void pointEdgeSquaredDistance(const Vec3& p, const Vec3& a, const Vec3& b, SquaredDistance<3>& out, bool withHessian);

/// x = (p, q).
void pointPointSquaredDistance(const Vec3& p, const Vec3& q, SquaredDistance<2>& out, bool withHessian);

} // namespace flexgraph::collision
