#pragma once
/// A closed box surface as a scene node: 8 corners, two outward triangles
/// per face, for the ray-trace contact tests (RayTraceNarrowPhase, DeepContacts.h).

#include <cstdio>
#include <string>

#include "framework/math/Types.h"

namespace flexgraph::test {

/// The box [lo, hi] as node `name`: MechanicalObject "dofs", MeshTopology,
/// then `model`. Corners numbered x fastest at z = lo, then at z = hi.
inline std::string boxNode(const std::string& name, const Vec3& lo, const Vec3& hi, const std::string& model) {
    std::string position;
    for (int k = 0; k < 8; ++k) {
        const Vec3 p((k % 4 == 1 || k % 4 == 2) ? hi.x() : lo.x(), (k % 4 >= 2) ? hi.y() : lo.y(),
                     k >= 4 ? hi.z() : lo.z());
        char buffer[96];
        std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g  ", p.x(), p.y(), p.z());
        position += buffer;
    }
    return R"(<Node name=")" + name + R"(">
    <MechanicalObject name="dofs" position=")" +
           position + R"("/>
    <MeshTopology triangles="0 2 1  0 3 2  4 5 6  4 6 7  0 1 5  0 5 4  3 7 6  3 6 2  0 4 7  0 7 3  1 2 6  1 6 5"/>
    )" + model +
           R"(
  </Node>)";
}

} // namespace flexgraph::test
