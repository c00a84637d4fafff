#pragma once
/// SOFA's loader transform (MeshLoader, SphereLoader): points are scaled per
/// axis, rotated by Euler angles in degrees about the fixed x, then y, then
/// z axes (R = Rz Ry Rx, SOFA's convention), then translated. Normals turn
/// with the cofactor of the scaling and the rotation, and are renormalised.

#include <vector>

#include "framework/math/Types.h"

namespace flexgraph {

/// R = Rz(c) Ry(b) Rx(a) for the angles (a, b, c) in degrees.
Mat3 sofaEulerRotation(const Vec3& degrees);

void transformPoints(std::vector<Vec3>& points, std::vector<Vec3>& normals, const Vec3& scale,
                     const Vec3& rotationDegrees, const Vec3& translation);

/// p -> A p + t; normals turn with the cofactor matrix of A (finite when A is singular) and are renormalised.
void transformPoints(std::vector<Vec3>& points, std::vector<Vec3>& normals, const Mat3& linear,
                     const Vec3& translation);

} // namespace flexgraph
