#pragma once
/// Scene text and configuration helpers for the beam tests.

#include <cstdio>
#include <string>
#include <vector>

#include "framework/math/Types.h"
#include "framework/mechanics/MechanicalSystem.h"

namespace flexgraph::test {

/// "x y z qx qy qz qw ..." with round-trip precision.
inline std::string framesText(const std::vector<Rigid3>& frames) {
    std::string s;
    char buffer[64];
    for (const Rigid3& f : frames) {
        const double v[7] = {f.center.x(),      f.center.y(),      f.center.z(),     f.orientation.x(),
                             f.orientation.y(), f.orientation.z(), f.orientation.w()};
        for (double x : v) {
            std::snprintf(buffer, sizeof buffer, "%.17g ", x);
            s += buffer;
        }
        s += ' ';
    }
    return s;
}

/// The configuration q moved rigidly: every frame's centre to Q x + c and orientation to Q R.
inline Configuration rigidlyMoved(const MechanicalSystem& system, const Configuration& q, const Quat& rotation,
                                  const Vec3& translation) {
    Configuration out = q;
    for (const MechanicalState* s : system.states)
        for (int i = 0; i < s->size(); ++i) {
            Rigid3 f = q.frame(s->layout(), static_cast<Index>(i));
            f.center = rotation * f.center + translation;
            f.orientation = (rotation * f.orientation).normalized();
            out.set<Rigid3Types>(s->layout(), static_cast<Index>(i), f);
        }
    return out;
}

} // namespace flexgraph::test
