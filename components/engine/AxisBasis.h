#pragma once
/// The axes of a shape of revolution (RingGenerator, TorusMeshGenerator):
/// the unit axis and the unit direction, normal to it, of the shape's first
/// node.

#include <string>
#include <utility>

#include "framework/core/Error.h"
#include "framework/math/Types.h"

namespace flexgraph {

/// `start` projected on the plane normal to `axis`, or, when `startSet` is
/// false, the world axis least aligned with `axis`. Throws ComponentError
/// when `axis` is zero ("axis is zero: " + `axisMeaning`) or `start` is zero
/// or parallel to it.
inline std::pair<Vec3, Vec3> axisBasis(const Vec3& axis, Vec3 start, bool startSet, const std::string& axisMeaning) {
    if (!(axis.norm() > 0))
        throw ComponentError("axis is zero: give " + axisMeaning);
    const Vec3 normal = axis.normalized();
    if (!startSet) {
        Eigen::Index least = 0;
        normal.cwiseAbs().minCoeff(&least);
        start = Vec3::Unit(least);
    }
    const double given = start.norm();
    start -= start.dot(normal) * normal;
    if (!(given > 0) || !(start.norm() > 1e-9 * given))
        throw ComponentError("startDirection is zero or parallel to axis");
    return {normal, start.normalized()};
}

} // namespace flexgraph
