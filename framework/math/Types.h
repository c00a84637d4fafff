#pragma once
/// Basic geometric types, all in double precision and SI units.

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flexgraph {

using Vec1 = Eigen::Matrix<double, 1, 1>; ///< a 1-D point (SOFA's Vec1d), e.g. a distance
using Vec2 = Eigen::Vector2d;             ///< texture coordinates (u, v), a 2-D point
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;
using DofVector = Eigen::VectorXd;

/// Index of a point (node) within one state.
using Index = std::uint32_t;

using Edge = std::array<Index, 2>;
using Triangle = std::array<Index, 3>;
using Quad = std::array<Index, 4>;
using Tetrahedron = std::array<Index, 4>;
using Hexahedron = std::array<Index, 8>;

/// A rigid frame: position of its origin (m) and orientation as a unit
/// quaternion. Text form, as in SOFA: "x y z qx qy qz qw".
struct Rigid3 {
    Vec3 center = Vec3::Zero();
    Quat orientation = Quat::Identity();

    bool operator==(const Rigid3& o) const {
        return center == o.center && orientation.coeffs() == o.orientation.coeffs();
    }
};

/// A rigid frame in the plane (SOFA's Rigid2d): position of its origin (m)
/// and rotation angle about z (rad). Text form, as in SOFA: "x y theta".
struct Rigid2 {
    Vec2 center = Vec2::Zero();
    double angle = 0.0;

    bool operator==(const Rigid2& o) const { return center == o.center && angle == o.angle; }
};

/// Mass properties of one rigid node: mass (kg) and inertia tensor about the
/// node's origin in the body frame (kg m^2).
struct RigidMass {
    double mass = 1.0;
    Mat3 inertia = Mat3::Identity();

    bool operator==(const RigidMass& o) const { return mass == o.mass && inertia == o.inertia; }
};

/// Mass properties of one planar rigid node: mass (kg) and inertia about
/// the origin per unit mass (m^2), as in SOFA's Rigid2dMass.
struct Rigid2Mass {
    double mass = 1.0;
    double inertia = 1.0;

    bool operator==(const Rigid2Mass& o) const { return mass == o.mass && inertia == o.inertia; }
};

} // namespace flexgraph
