#pragma once
/// The scene text of the tests' generated meshes (TetBox, HexBox,
/// TriangleSheet): points with round-trip precision for position="...",
/// element index lists for tetrahedra="..." and the like, and the points on a
/// coordinate plane (for fixed faces and loaded ends).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "framework/math/Types.h"

namespace flexgraph::test {

/// "x y z  x y z  ..." with 17 significant digits, so the scene reads back the same doubles.
inline std::string pointsText(const std::vector<Vec3>& points) {
    std::string s;
    char buffer[96];
    for (const Vec3& x : points) {
        std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g  ", x.x(), x.y(), x.z());
        s += buffer;
    }
    return s;
}

/// "a b c d  a b c d  ...": each element's point indices, elements apart by two spaces.
template <std::size_t N>
std::string elementsText(const std::vector<std::array<int, N>>& elements) {
    std::string s;
    for (const auto& element : elements) {
        for (int n : element)
            s += std::to_string(n) + " ";
        s += " ";
    }
    return s;
}

/// Indices of the points whose coordinate `axis` is `value` (within 1e-9).
inline std::vector<int> pointsOn(const std::vector<Vec3>& points, int axis, double value) {
    std::vector<int> out;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (std::abs(points[i][axis] - value) < 1e-9)
            out.push_back(static_cast<int>(i));
    return out;
}

} // namespace flexgraph::test
