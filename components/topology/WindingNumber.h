#pragma once
/// The generalized winding number of a triangle surface at a point (Jacobson,
/// Kavan and Sorkine-Hornung 2013): the sum of the solid angles the oriented
/// triangles subtend at the point, over 4 pi. For a closed, consistently
/// oriented surface (every directed edge matched by its reverse) it is an
/// integer off the surface: 1 inside an outward-oriented closed surface, 0
/// outside, and the number of nested shells where shells overlap. It needs no
/// ray and so has no ray-through-an-edge or ray-through-a-vertex cases.

#include <vector>

#include "framework/math/Types.h"

namespace flexgraph {

/// The winding number at `p` (not on the surface) of `triangles` over `points`.
double windingNumber(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles, const Vec3& p);

} // namespace flexgraph
