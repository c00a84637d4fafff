#include "components/loader/PointTransform.h"

#include <numbers>

namespace flexgraph {

Mat3 sofaEulerRotation(const Vec3& degrees) {
    const Vec3 a = degrees * (std::numbers::pi / 180);
    return (Eigen::AngleAxisd(a.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
            Eigen::AngleAxisd(a.x(), Vec3::UnitX()))
        .toRotationMatrix();
}

void transformPoints(std::vector<Vec3>& points, std::vector<Vec3>& normals, const Vec3& scale,
                     const Vec3& rotationDegrees, const Vec3& translation) {
    const bool rotates = rotationDegrees != Vec3::Zero();
    const Mat3 rotation = sofaEulerRotation(rotationDegrees);
    // Without a rotation the points are only scaled and shifted, bit for bit as before rotations existed.
    for (Vec3& p : points)
        p = (rotates ? Vec3(rotation * p.cwiseProduct(scale)) : Vec3(p.cwiseProduct(scale))) + translation;
    if (scale == Vec3(1, 1, 1) && !rotates)
        return;
    // The cofactor of the scaling is finite when a factor is 0, unlike its inverse.
    const Vec3 cofactor(scale.y() * scale.z(), scale.x() * scale.z(), scale.x() * scale.y());
    for (Vec3& n : normals) {
        n = rotation * n.cwiseProduct(cofactor);
        if (const double length = n.norm(); length > 0)
            n /= length;
    }
}

void transformPoints(std::vector<Vec3>& points, std::vector<Vec3>& normals, const Mat3& linear,
                     const Vec3& translation) {
    for (Vec3& p : points)
        p = linear * p + translation;
    Mat3 cofactor;
    for (int i = 0; i < 3; ++i)
        cofactor.row(i) = linear.row((i + 1) % 3).cross(linear.row((i + 2) % 3));
    for (Vec3& n : normals) {
        n = cofactor * n;
        if (const double length = n.norm(); length > 0)
            n /= length;
    }
}

} // namespace flexgraph
