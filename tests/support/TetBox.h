#pragma once
/// A box [0, size] meshed with nx x ny x nz cubes, each cut into 6 positively
/// oriented tetrahedra around its main diagonal (Kuhn's subdivision, the same
/// in every cube, so neighbouring cubes share their faces' triangles): the
/// tetrahedral meshes of the FEM tests (formulations, stretch, CalculiX).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "framework/math/Types.h"

#include "support/MeshText.h"

namespace flexgraph::test {

struct TetBox {
    int nx = 1, ny = 1, nz = 1;
    std::vector<Vec3> points;
    std::vector<std::array<int, 4>> tetrahedra;

    int node(int i, int j, int k) const { return i + (nx + 1) * (j + (ny + 1) * k); }

    /// "x y z ..." with round-trip precision, for position="...".
    static std::string text(const std::vector<Vec3>& p) { return pointsText(p); }
    std::string positionText() const { return pointsText(points); }
    std::string tetrahedraText() const { return elementsText(tetrahedra); }
    /// Indices of the points with coordinate `axis` equal to `value`.
    std::vector<int> pointsOn(int axis, double value) const { return test::pointsOn(points, axis, value); }
};

inline TetBox tetBox(int nx, int ny, int nz, const Vec3& size) {
    TetBox box{nx, ny, nz, {}, {}};
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i)
                box.points.emplace_back(size.x() * i / nx, size.y() * j / ny, size.z() * k / nz);
    const std::array<std::array<int, 3>, 6> orders{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                for (const auto& order : orders) {
                    // The path 000 -> e_a -> e_a + e_b -> 111 along the axes in `order`.
                    std::array<int, 3> c{i, j, k};
                    std::array<int, 4> t;
                    t[0] = box.node(c[0], c[1], c[2]);
                    for (int s = 0; s < 3; ++s) {
                        ++c[order[s]];
                        t[s + 1] = box.node(c[0], c[1], c[2]);
                    }
                    const Vec3 x0 = box.points[t[0]];
                    const double v = (box.points[t[1]] - x0).dot((box.points[t[2]] - x0).cross(box.points[t[3]] - x0));
                    if (v < 0)
                        std::swap(t[1], t[2]);
                    box.tetrahedra.push_back(t);
                }
    return box;
}

} // namespace flexgraph::test
