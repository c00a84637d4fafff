/// Contacts of penetrated primitives: see DeepContacts.h.

#include "components/collision/DeepContacts.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace flexgraph::collision {

namespace {

/// Ray parameters closer than this fraction of the ray's reach are one point.
constexpr double coincident = 1e-9;

Vec3 unitNormal(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = (b - a).cross(c - a);
    const double length = n.norm();
    return length > 0 ? Vec3(n / length) : Vec3(Vec3::Zero());
}

Box exactBounds(const CollisionModel& model, const ModelGeometry& g) {
    Box box{g.x[model.points().front()], g.x[model.points().front()]};
    for (Index p : model.points())
        box.merge(Box{g.x[p], g.x[p]});
    return box;
}

bool inside(const Box& box, const Vec3& p) {
    return (p.array() >= box.lo.array()).all() && (p.array() <= box.hi.array()).all();
}

/// The first hit of the ray origin + t dir (t > tMin >= 0) on the model's
/// candidate triangles, skipping those holding `skip` (>= 0); -1 for none.
/// Equal parameters go to the lower triangle index.
int firstHit(const CollisionModel& model, const ModelGeometry& g, const std::vector<int>& candidates,
             const Vec3& origin, const Vec3& dir, long skip, double tMin, double& t, double& u, double& v) {
    int best = -1;
    for (int j : candidates) {
        const Triangle& tri = model.triangles()[static_cast<std::size_t>(j)];
        if (skip >= 0 && (tri[0] == static_cast<Index>(skip) || tri[1] == static_cast<Index>(skip) ||
                          tri[2] == static_cast<Index>(skip)))
            continue;
        double tj = 0, uj = 0, vj = 0;
        if (!rayTriangle(origin, dir, g.x[tri[0]], g.x[tri[1]], g.x[tri[2]], tj, uj, vj) || tj <= tMin)
            continue;
        if (best < 0 || tj < t) {
            best = j;
            t = tj, u = uj, v = vj;
        }
    }
    return best;
}

/// A length past which no ray from A's points hits B: the diagonal of both models' bounds.
double rayReach(const CollisionModel& a, const ModelGeometry& ga, const CollisionModel& b, const ModelGeometry& gb) {
    Box both = exactBounds(a, ga);
    both.merge(exactBounds(b, gb));
    return 1.01 * (both.hi - both.lo).norm() + 1e-12;
}

Vec3 triangleNormal(const CollisionModel& model, const ModelGeometry& g, int j) {
    const Triangle& t = model.triangles()[static_cast<std::size_t>(j)];
    return unitNormal(g.x[t[0]], g.x[t[1]], g.x[t[2]]);
}

} // namespace

void pointNormals(const CollisionModel& model, const std::vector<Vec3>& x, std::vector<Vec3>& normals) {
    normals.assign(x.size(), Vec3::Zero());
    for (const Triangle& t : model.normalTriangles()) {
        const Vec3 n = unitNormal(x[t[0]], x[t[1]], x[t[2]]);
        for (Index p : t)
            normals[p] += n;
    }
    // SOFA's quad normal: the cross product of its diagonals.
    for (const Quad& q : model.normalQuads()) {
        const Vec3 n = (x[q[2]] - x[q[0]]).cross(x[q[3]] - x[q[1]]);
        const double length = n.norm();
        if (length > 0)
            for (Index p : q)
                normals[p] += n / length;
    }
    for (Vec3& n : normals) {
        const double length = n.norm();
        n = length > 1e-3 ? Vec3(n / length) : Vec3(Vec3::Zero());
    }
}

bool pointInTetrahedron(const Vec3& p, const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                        TetrahedronHit& out) {
    Mat3 m;
    m.col(0) = b - a;
    m.col(1) = c - a;
    m.col(2) = d - a;
    const double scale = std::max({m.col(0).norm(), m.col(1).norm(), m.col(2).norm()});
    if (!(std::abs(m.determinant()) > 1e-12 * scale * scale * scale))
        return false;
    const Mat3 inverse = m.inverse();
    const Vec3 b0 = inverse * (p - a);
    if (b0[0] < 0 || b0[1] < 0 || b0[2] < 0 || b0.sum() > 1)
        return false;
    // The nearest face along -n: the planes b_c = 0, and b_0 + b_1 + b_2 = 1 (SOFA's thresholds).
    const Vec3 direction = inverse * (-n);
    double l = 1e10;
    for (int k = 0; k < 3; ++k)
        if (direction[k] < -1e-10)
            l = std::min(l, -b0[k] / direction[k]);
    if (direction.sum() > 1e-10)
        l = std::min(l, (1 - b0.sum()) / direction.sum());
    if (l >= 1e9)
        l = 0;
    out.depth = l;
    out.contact = p - l * n;
    const Vec3 bx = b0 + l * direction;
    out.weights = Eigen::Vector4d(1 - bx.sum(), bx[0], bx[1], bx[2]);
    return true;
}

bool rayTriangle(const Vec3& origin, const Vec3& dir, const Vec3& a, const Vec3& b, const Vec3& c, double& t, double& u,
                 double& v) {
    const Vec3 e0 = b - a, e1 = c - a;
    const Vec3 pvec = dir.cross(e1);
    const double det = e0.dot(pvec);
    if (!(std::abs(det) > 1e-14 * e0.norm() * e1.norm() * dir.norm()))
        return false; // parallel to the plane, or degenerate
    const double inverse = 1 / det;
    const Vec3 tvec = origin - a;
    u = tvec.dot(pvec) * inverse;
    if (u < 0 || u > 1)
        return false;
    const Vec3 qvec = tvec.cross(e0);
    v = dir.dot(qvec) * inverse;
    if (v < 0 || u + v > 1)
        return false;
    t = e1.dot(qvec) * inverse;
    return t > 0;
}

void findDeepPenetrations(const CollisionModel& a, const ModelGeometry& ga, const std::vector<Vec3>& normalsA,
                          const CollisionModel& b, const ModelGeometry& gb, std::vector<int>& buffer,
                          std::vector<DeepPointTriangle>& out) {
    if (a.points().empty() || b.points().empty())
        return;
    const Box boundsB = exactBounds(b, gb);
    const double reach = rayReach(a, ga, b, gb);
    for (Index p : a.points()) {
        const Vec3& x = ga.x[p];
        const Vec3& n = normalsA[p];
        if (!inside(boundsB, x) || n.isZero(0))
            continue;
        const Vec3 dir = -n;
        const Vec3 end = x + reach * dir;
        double t = 0, u = 0, v = 0;
        gb.triangles.rayCandidates(x, end, buffer);
        const int hit = firstHit(b, gb, buffer, x, dir, -1, 0.0, t, u, v);
        if (hit < 0)
            continue;
        // B's surface must face A's where the ray leaves it.
        const Vec3 own = triangleNormal(a, ga, a.firstTriangles()[p]);
        if (own.dot(triangleNormal(b, gb, hit)) > 0)
            continue;
        // A's own far side comes after B's exit: P is inside B. Hits within
        // rounding of P are A's own surface at P (another triangle through a
        // vertex at P: SOFA's torus collision meshes are two coincident shells).
        double t2 = 0, u2 = 0, v2 = 0;
        ga.triangles.rayCandidates(x, end, buffer);
        const int back = firstHit(a, ga, buffer, x, dir, static_cast<long>(p), coincident * reach, t2, u2, v2);
        if (back < 0 || t2 < t || own.dot(triangleNormal(a, ga, back)) > 0)
            continue;
        out.push_back({.point = p, .triangle = hit, .weights = Vec3(1 - u - v, u, v), .normal = n, .depth = t});
    }
}

void markPointsInside(const CollisionModel& a, const ModelGeometry& ga, const std::vector<Vec3>& normalsA,
                      const CollisionModel& b, const ModelGeometry& gb, std::vector<int>& buffer,
                      std::vector<char>& marks) {
    if (a.points().empty() || b.points().empty())
        return;
    const Box boundsB = exactBounds(b, gb);
    const double reach = rayReach(a, ga, b, gb);
    const Vec3 oblique = Vec3(0.5377, -0.3112, 0.7835).normalized();
    std::vector<double> hitParameters;
    for (Index p : a.points()) {
        const Vec3& x = ga.x[p];
        if (marks[p] != 0 || !inside(boundsB, x))
            continue;
        const Vec3 dir = normalsA[p].isZero(0) ? oblique : Vec3(-normalsA[p]);
        gb.triangles.rayCandidates(x, x + reach * dir, buffer);
        hitParameters.clear();
        for (int j : buffer) {
            const Triangle& t = b.triangles()[static_cast<std::size_t>(j)];
            double tj = 0, u = 0, v = 0;
            if (rayTriangle(x, dir, gb.x[t[0]], gb.x[t[1]], gb.x[t[2]], tj, u, v))
                hitParameters.push_back(tj);
        }
        // Equal parameters are one crossing: a shared edge, or coincident shells.
        std::sort(hitParameters.begin(), hitParameters.end());
        int crossings = 0;
        for (std::size_t k = 0; k < hitParameters.size(); ++k)
            crossings += k == 0 || hitParameters[k] - hitParameters[k - 1] > coincident * reach ? 1 : 0;
        marks[p] = static_cast<char>(crossings % 2);
    }
}

} // namespace flexgraph::collision
