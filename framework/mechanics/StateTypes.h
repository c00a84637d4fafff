#pragma once
/// The two kinds of mechanical state and how their values sit in the flat
/// vectors of a compiled system.
///
/// A system has a coordinate vector q (nq numbers: 3 per Vec3 point, 7 per
/// Rigid3 frame: x y z qx qy qz qw) and DOF vectors for velocities, forces and
/// increments (nv numbers: 3 per Vec3 point, 6 per Rigid3 frame: linear part
/// first, then the world-frame angular part). This is MuJoCo's qpos/qvel split.

#include "framework/math/Rotation.h"
#include "framework/math/Types.h"

namespace flexgraph {

enum class StateKind { Vec3, Rigid3 };

/// Where one state's values start in the system vectors (set by the compiler).
struct StateLayout {
    int coordOffset = -1;
    int dofOffset = -1;
    int size = 0; ///< number of points or frames
};

struct Vec3Types {
    using Coord = Vec3;
    using Deriv = Vec3;
    static constexpr StateKind kind = StateKind::Vec3;
    static constexpr int coordSize = 3;
    static constexpr int dofSize = 3;
    static constexpr const char* name = "Vec3d";

    static Coord read(const double* q) { return Vec3(q[0], q[1], q[2]); }
    static void write(const Coord& c, double* q) {
        q[0] = c.x();
        q[1] = c.y();
        q[2] = c.z();
    }
    static Vec3 center(const Coord& c) { return c; }
    static Coord retract(const Coord& c, const double* dx, double alpha) {
        return c + alpha * Vec3(dx[0], dx[1], dx[2]);
    }
};

struct Rigid3Types {
    using Coord = Rigid3;
    using Deriv = Vec6;
    static constexpr StateKind kind = StateKind::Rigid3;
    static constexpr int coordSize = 7;
    static constexpr int dofSize = 6;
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

inline int coordSize(StateKind k) {
    return k == StateKind::Vec3 ? 3 : 7;
}
inline int dofSize(StateKind k) {
    return k == StateKind::Vec3 ? 3 : 6;
}

} // namespace flexgraph
