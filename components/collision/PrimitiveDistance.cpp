/// The closest features of each pair, then one envelope-theorem evaluation
/// (see PrimitiveDistance.h) for all pair kinds.

#include "components/collision/PrimitiveDistance.h"

#include <algorithm>

#include <Eigen/Dense>

namespace flexgraph::collision {

namespace {

double clamp01(double v) {
    return std::clamp(v, 0.0, 1.0);
}

/// r = sum_i c_i x_i, with c = c(w) at the minimiser and `directions`
/// columns e_j = dc/dw_j of the free parameters (m of them, 0 to 2).
template <int N>
struct AffinePair {
    Eigen::Matrix<double, N, 1> c;
    Eigen::Matrix<double, N, 2> directions = Eigen::Matrix<double, N, 2>::Zero();
    int freeParameters = 0;

    void addDirection(const Eigen::Matrix<double, N, 1>& e) { directions.col(freeParameters++) = e; }
};

template <int N>
void evaluate(const std::array<Vec3, N>& x, const AffinePair<N>& pair, SquaredDistance<N>& out, bool withHessian) {
    Vec3 r = Vec3::Zero();
    for (int i = 0; i < N; ++i)
        r += pair.c[i] * x[i];
    out.value = r.squaredNorm();
    for (int i = 0; i < N; ++i)
        out.gradient.template segment<3>(3 * i) = 2 * pair.c[i] * r;
    if (!withHessian)
        return;

    // D_xx = 2 c c^T (x) I3.
    out.hessian.setZero();
    for (int i = 0; i < N; ++i)
        for (int k = 0; k < N; ++k)
            out.hessian.template block<3, 3>(3 * i, 3 * k).diagonal().setConstant(2 * pair.c[i] * pair.c[k]);
    const int m = pair.freeParameters;
    if (m == 0)
        return;

    // u_j = dr/dw_j; D_xw blocks 2 (e_ij r + c_i u_j); D_ww = 2 u^T u.
    Eigen::Matrix<double, 3, 2> u = Eigen::Matrix<double, 3, 2>::Zero();
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < N; ++i)
            u.col(j) += pair.directions(i, j) * x[i];
    Eigen::Matrix<double, 3 * N, 2> dxw = Eigen::Matrix<double, 3 * N, 2>::Zero();
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < N; ++i)
            dxw.template block<3, 1>(3 * i, j) = 2 * (pair.directions(i, j) * r + pair.c[i] * u.col(j));
    if (m == 1) {
        const double dww = 2 * u.col(0).squaredNorm();
        if (dww > 0)
            out.hessian.noalias() -= dxw.col(0) * dxw.col(0).transpose() / dww;
        return;
    }
    const Eigen::Matrix2d dww = 2 * u.transpose() * u;
    const double det = dww.determinant();
    if (!(det > 0))
        return; // degenerate features: handled by the callers' fallbacks
    out.hessian.noalias() -= dxw * dww.inverse() * dxw.transpose();
}

/// The pair of a point and the segment (a, b), x = (p, a, b), closest at parameter t.
AffinePair<3> pointEdgePair(double t) {
    AffinePair<3> pair;
    pair.c << 1, -(1 - t), -t;
    if (t > 0 && t < 1)
        pair.addDirection(Eigen::Vector3d(0, 1, -1));
    return pair;
}

double pointEdgeParameter(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double length2 = ab.squaredNorm();
    return length2 > 0 ? clamp01((p - a).dot(ab) / length2) : 0.0;
}

/// The closest point on the edges of a degenerate triangle (a, b, c).
TriangleClosest closestOnDegenerateTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    using Region = TriangleClosest::Region;
    TriangleClosest best;
    double bestDistance = std::numeric_limits<double>::infinity();
    const std::array<Vec3, 3> v{a, b, c};
    const std::array<Region, 3> edges{Region::EdgeAB, Region::EdgeBC, Region::EdgeCA};
    const std::array<Region, 3> vertices{Region::VertexA, Region::VertexB, Region::VertexC};
    for (int e = 0; e < 3; ++e) {
        const int i = e, j = (e + 1) % 3;
        const double t = pointEdgeParameter(p, v[i], v[j]);
        const Vec3 q = (1 - t) * v[i] + t * v[j];
        const double d = (p - q).squaredNorm();
        if (!(d < bestDistance))
            continue;
        bestDistance = d;
        best.point = q;
        best.weights.setZero();
        best.weights[i] = 1 - t;
        best.weights[j] = t;
        best.region = t == 0 ? vertices[i] : t == 1 ? vertices[j] : edges[e];
    }
    return best;
}

/// The pair (p, a, b, c) at the closest point `tc`.
AffinePair<4> pointTrianglePair(const TriangleClosest& tc) {
    using Region = TriangleClosest::Region;
    AffinePair<4> pair;
    pair.c << 1, -tc.weights[0], -tc.weights[1], -tc.weights[2];
    // Along an edge from vertex i to j the parameter moves weight from i to j.
    const auto edge = [&](int i, int j) {
        Eigen::Vector4d e = Eigen::Vector4d::Zero();
        e[1 + i] = 1;
        e[1 + j] = -1;
        pair.addDirection(e);
    };
    switch (tc.region) {
    case Region::VertexA:
    case Region::VertexB:
    case Region::VertexC:
        break;
    case Region::EdgeAB:
        edge(0, 1);
        break;
    case Region::EdgeBC:
        edge(1, 2);
        break;
    case Region::EdgeCA:
        edge(2, 0);
        break;
    case Region::Face:
        edge(0, 1);
        edge(0, 2);
        break;
    }
    return pair;
}

AffinePair<4> edgeEdgePair(const Eigen::Vector2d& st) {
    AffinePair<4> pair;
    const double s = st[0], t = st[1];
    pair.c << 1 - s, s, -(1 - t), -t;
    if (s > 0 && s < 1)
        pair.addDirection(Eigen::Vector4d(-1, 1, 0, 0));
    if (t > 0 && t < 1)
        pair.addDirection(Eigen::Vector4d(0, 0, 1, -1));
    return pair;
}

} // namespace

TriangleClosest closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    using Region = TriangleClosest::Region;
    const Vec3 ab = b - a, ac = c - a;
    const double area2 = ab.cross(ac).squaredNorm();
    // A sliver (sin of its angle below 1e-5) is its edges: the Voronoi
    // tests below cancel to noise on it (products of size 1 differing by
    // h^2), and its edges are within half its width of any point on it.
    if (!(area2 > 1e-10 * ab.squaredNorm() * ac.squaredNorm()))
        return closestOnDegenerateTriangle(p, a, b, c);

    TriangleClosest out;
    const auto at = [&](Region region, double u, double v, double w) {
        out.region = region;
        out.weights = Vec3(u, v, w);
        out.point = u * a + v * b + w * c;
        return out;
    };
    // Voronoi regions of the vertices, then of the edges, else the face.
    const Vec3 ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
        return at(Region::VertexA, 1, 0, 0);
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
        return at(Region::VertexB, 0, 1, 0);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double t = d1 / (d1 - d3);
        return at(Region::EdgeAB, 1 - t, t, 0);
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
        return at(Region::VertexC, 0, 0, 1);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double t = d2 / (d2 - d6);
        return at(Region::EdgeCA, 1 - t, 0, t);
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return at(Region::EdgeBC, 0, 1 - t, t);
    }
    const double denom = 1.0 / (va + vb + vc);
    const double v = vb * denom, w = vc * denom;
    return at(Region::Face, 1 - v - w, v, w);
}

Eigen::Vector2d closestOnSegments(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
    const Vec3 d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    if (a == 0 && e == 0)
        return {0, 0};
    if (a == 0)
        return {0, clamp01(f / e)};
    const double c = d1.dot(r);
    if (e == 0)
        return {clamp01(-c / a), 0};
    const double b = d1.dot(d2);
    const double denom = a * e - b * b;
    // Parallel segments (sin^2 of the angle below 1e-14): any s is a
    // minimiser of the lines' distance; start from s = 0.
    double s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
    double t = (b * s + f) / e;
    if (t < 0) {
        t = 0;
        s = clamp01(-c / a);
    } else if (t > 1) {
        t = 1;
        s = clamp01((b - c) / a);
    }
    return {s, t};
}

double pointTriangleSquaredDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    return (p - closestOnTriangle(p, a, b, c).point).squaredNorm();
}

void pointTriangleSquaredDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, SquaredDistance<4>& out,
                                  bool withHessian) {
    evaluate<4>({p, a, b, c}, pointTrianglePair(closestOnTriangle(p, a, b, c)), out, withHessian);
}

double edgeEdgeSquaredDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
    const Eigen::Vector2d st = closestOnSegments(a0, a1, b0, b1);
    return ((a0 + st[0] * (a1 - a0)) - (b0 + st[1] * (b1 - b0))).squaredNorm();
}

void edgeEdgeSquaredDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1, SquaredDistance<4>& out,
                             bool withHessian) {
    evaluate<4>({a0, a1, b0, b1}, edgeEdgePair(closestOnSegments(a0, a1, b0, b1)), out, withHessian);
}

double pointEdgeSquaredDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
    const double t = pointEdgeParameter(p, a, b);
    return (p - ((1 - t) * a + t * b)).squaredNorm();
}

void pointEdgeSquaredDistance(const Vec3& p, const Vec3& a, const Vec3& b, SquaredDistance<3>& out, bool withHessian) {
    evaluate<3>({p, a, b}, pointEdgePair(pointEdgeParameter(p, a, b)), out, withHessian);
}

void pointPointSquaredDistance(const Vec3& p, const Vec3& q, SquaredDistance<2>& out, bool withHessian) {
    AffinePair<2> pair;
    pair.c << 1, -1;
    evaluate<2>({p, q}, pair, out, withHessian);
}

} // namespace flexgraph::collision
