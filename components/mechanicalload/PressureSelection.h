#pragma once
/// Choosing the loaded elements of a pressure load (SurfacePressureForceField,
/// TrianglePressureForceField, QuadPressureForceField) and checking them:
/// listed element indices must name elements of the topology, once each, and
/// every loaded triangle or quad must have a non-zero area at rest (a
/// degenerate element has no normal and is a sign of a broken mesh).

#include <string>
#include <vector>

#include "framework/math/Types.h"

namespace flexgraph::pressure {

/// `list` checked against `count` elements of `topology` (ComponentError
/// naming `field` on an index out of range or repeated).
std::vector<Index> checkedElementList(const std::vector<Index>& list, std::size_t count, const std::string& topology,
                                      const std::string& field, const std::string& noun);

/// Twice the area vector (ab x ac) of a triangle (m^2).
inline Vec3 doubleAreaVector(const Vec3& a, const Vec3& b, const Vec3& c) {
    return (b - a).cross(c - a);
}

/// Throws unless the element `k` of `what` ("triangle", "quad") with these
/// corners has a non-zero area at rest.
void requireNonZeroArea(const std::vector<Vec3>& rest, const std::vector<Index>& corners, std::size_t k,
                        const std::string& what, const std::string& topology);

/// SOFA's plane selection: a point whose rest position has dmin < x . normal < dmax.
inline bool inSlab(const Vec3& x, const Vec3& normal, double dmin, double dmax) {
    const double d = x.dot(normal);
    return d > dmin && d < dmax;
}

/// SOFA's box selection: min <= x <= max in each coordinate.
inline bool inBox(const Vec3& x, const Vec3& min, const Vec3& max) {
    return (x.array() >= min.array()).all() && (x.array() <= max.array()).all();
}

} // namespace flexgraph::pressure
