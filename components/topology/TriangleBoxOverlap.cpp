#include "components/topology/TriangleBoxOverlap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace flexgraph {

namespace {

/// Whether `axis` separates the triangle (vertices relative to the box
/// centre) from the box. A zero axis (an edge parallel to a box axis) never
/// separates: its projections are both the point 0.
bool separates(const Vec3& axis, const std::array<Vec3, 3>& v, const Vec3& half) {
    const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
    const double radius = half.x() * std::abs(axis.x()) + half.y() * std::abs(axis.y()) + half.z() * std::abs(axis.z());
    return std::min({p0, p1, p2}) > radius || std::max({p0, p1, p2}) < -radius;
}

} // namespace

bool triangleOverlapsBox(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& centre, const Vec3& half) {
    const std::array<Vec3, 3> v = {a - centre, b - centre, c - centre};
    // The box's face normals: the triangle's bounding box against the box.
    for (int k = 0; k < 3; ++k) {
        const double lo = std::min({v[0][k], v[1][k], v[2][k]}), hi = std::max({v[0][k], v[1][k], v[2][k]});
        if (lo > half[k] || hi < -half[k])
            return false;
    }
    const std::array<Vec3, 3> edges = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
    if (separates(edges[0].cross(edges[1]), v, half)) // the triangle's plane
        return false;
    for (const Vec3& e : edges)
        for (int k = 0; k < 3; ++k)
            if (separates(Vec3::Unit(k).cross(e), v, half))
                return false;
    return true;
}

} // namespace flexgraph
