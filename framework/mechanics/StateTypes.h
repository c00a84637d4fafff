#pragma once
/// The kinds of mechanical state and how their values sit in the flat vectors
/// of a compiled system.
///
/// A system has a coordinate vector q (nq numbers: 1, 2 or 3 per Vec1, Vec2
/// or Vec3 point, 7 per Rigid3 frame: x y z qx qy qz qw, 3 per Rigid2 frame:
/// x y theta) and DOF vectors for velocities, forces and increments (nv
/// numbers: 1, 2 or 3 per point, 6 per Rigid3 frame: linear part first, then
/// the world-frame angular part, 3 per Rigid2 frame: vx vy omega). This is
/// MuJoCo's qpos/qvel split. Points of every dimension and planar frames
/// move additively (a planar rotation is its angle); only Rigid3 frames turn
/// by the exponential map.
///
/// Vec1 and Vec2 are SOFA's 1-D and 2-D points: mostly the outputs of
/// nonlinear mappings (a distance is a Vec1 point). Where 3-D positions are
/// needed (gravity, rendering, exporters, centers()), a Vec1 point x is
/// (x, 0, 0) and a Vec2 point (x, y) is (x, y, 0), as SOFA's DataTypes::get.

#include "framework/math/Rotation.h"
#include "framework/math/Types.h"

namespace flexgraph {

enum class StateKind { Vec3, Rigid3, Vec1, Vec2, Rigid2 };

/// Where one state's values start in the system vectors (set by the compiler).
struct StateLayout {
    int coordOffset = -1;
    int dofOffset = -1;
    int size = 0; ///< number of points or frames
};

/// Points of dimension N (1, 2 or 3): coordinates and DOFs are the same N numbers.
template <int N>
struct VecTypes {
    static_assert(N >= 1 && N <= 3);
    using Coord = Eigen::Matrix<double, N, 1>;
    using Deriv = Coord;
    static constexpr StateKind kind = N == 1 ? StateKind::Vec1 : N == 2 ? StateKind::Vec2 : StateKind::Vec3;
    static constexpr int coordSize = N;
    static constexpr int dofSize = N;
    static constexpr int spatialSize = N; ///< translational DOFs, first in each point's DOFs
    static constexpr const char* name = N == 1 ? "Vec1d" : N == 2 ? "Vec2d" : "Vec3d";

    static Coord read(const double* q) { return Eigen::Map<const Coord>(q); }
    static void write(const Coord& c, double* q) {
        for (int i = 0; i < N; ++i)
            q[i] = c[i];
    }
    /// The point in 3-D: missing coordinates are 0.
    static Vec3 center(const Coord& c) {
        Vec3 p = Vec3::Zero();
        p.head<N>() = c;
        return p;
    }
    static Coord retract(const Coord& c, const double* dx, double alpha) {
        return c + alpha * Eigen::Map<const Coord>(dx);
    }
};

using Vec1Types = VecTypes<1>;
using Vec2Types = VecTypes<2>;
using Vec3Types = VecTypes<3>;

struct Rigid3Types {
    using Coord = Rigid3;
    using Deriv = Vec6;
    static constexpr StateKind kind = StateKind::Rigid3;
    static constexpr int coordSize = 7;
    static constexpr int dofSize = 6;
    static constexpr int spatialSize = 3; ///< translational DOFs, first in each frame's DOFs
    static constexpr const char* name = "Rigid3d";

    static Coord read(const double* q) {
        Rigid3 r;
        r.center = Vec3(q[0], q[1], q[2]);
        r.orientation.coeffs() << q[3], q[4], q[5], q[6];
        return r;
    }
    static void write(const Coord& c, double* q) {
        for (int i = 0; i < 3; ++i)
            q[i] = c.center[i];
        for (int i = 0; i < 4; ++i)
            q[3 + i] = c.orientation.coeffs()[i];
    }
    static Vec3 center(const Coord& c) { return c.center; }
    /// Translation adds; rotation is left-multiplied by exp(alpha * w).
    static Coord retract(const Coord& c, const double* dx, double alpha) {
        Rigid3 r;
        r.center = c.center + alpha * Vec3(dx[0], dx[1], dx[2]);
        r.orientation = rotation::retract(c.orientation, alpha * Vec3(dx[3], dx[4], dx[5]));
        return r;
    }
};

/// SOFA's 2-D rigid frames: the origin moves in the plane z = 0 and the
/// frame turns about z by its angle. Coordinates and DOFs are the same three
/// numbers (x y theta / vx vy omega), so a frame moves additively.
struct Rigid2Types {
    using Coord = Rigid2;
    using Deriv = Vec3;
    static constexpr StateKind kind = StateKind::Rigid2;
    static constexpr int coordSize = 3;
    static constexpr int dofSize = 3;
    static constexpr int spatialSize = 2; ///< translational DOFs, first in each frame's DOFs
    static constexpr const char* name = "Rigid2d";

    static Coord read(const double* q) { return Rigid2{Vec2(q[0], q[1]), q[2]}; }
    static void write(const Coord& c, double* q) {
        q[0] = c.center.x();
        q[1] = c.center.y();
        q[2] = c.angle;
    }
    static Vec3 center(const Coord& c) { return Vec3(c.center.x(), c.center.y(), 0.0); }
    static Coord retract(const Coord& c, const double* dx, double alpha) {
        return Rigid2{c.center + alpha * Vec2(dx[0], dx[1]), c.angle + alpha * dx[2]};
    }
};

/// Whether a state of kind k holds points (Vec1, Vec2, Vec3), not frames.
constexpr bool isPointKind(StateKind k) {
    return k == StateKind::Vec1 || k == StateKind::Vec2 || k == StateKind::Vec3;
}
/// Whether q (-) q0 is a plain subtraction for kind k: all but Rigid3.
constexpr bool isAdditiveKind(StateKind k) {
    return k != StateKind::Rigid3;
}
/// The dimension of a kind's positions (3 for Rigid3's frame origins, 2 for Rigid2's).
constexpr int spatialSize(StateKind k) {
    return k == StateKind::Vec1 ? 1 : k == StateKind::Vec2 || k == StateKind::Rigid2 ? 2 : 3;
}
constexpr int coordSize(StateKind k) {
    return k == StateKind::Rigid3 ? 7 : k == StateKind::Rigid2 ? 3 : spatialSize(k);
}
constexpr int dofSize(StateKind k) {
    return k == StateKind::Rigid3 ? 6 : k == StateKind::Rigid2 ? 3 : spatialSize(k);
}
/// SOFA's template name of a kind ("Vec1d", ..., "Rigid3d").
constexpr const char* stateTemplateName(StateKind k) {
    switch (k) {
    case StateKind::Vec1:
        return Vec1Types::name;
    case StateKind::Vec2:
        return Vec2Types::name;
    case StateKind::Vec3:
        return Vec3Types::name;
    case StateKind::Rigid3:
        return Rigid3Types::name;
    case StateKind::Rigid2:
        return Rigid2Types::name;
    }
    return "?";
}

} // namespace flexgraph
