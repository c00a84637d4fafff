#pragma once
/// Exact overlap of a triangle and an axis-aligned box by the separating-axis
/// theorem: the two convex sets are disjoint iff their projections are
/// disjoint on one of 13 axes (the box's 3 face normals, the triangle's
/// normal, and the 9 cross products of a box axis with a triangle edge).
/// The box is closed: a triangle that only touches a face, edge or corner
/// overlaps it. Lengths in any consistent unit.

#include "framework/math/Types.h"

namespace flexgraph {

/// Whether triangle (a, b, c) meets the box of centre `centre` and half
/// widths `half` (all >= 0), boundaries included.
bool triangleOverlapsBox(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& centre, const Vec3& half);

} // namespace flexgraph
