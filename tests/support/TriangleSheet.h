#pragma once
/// A rectangle [0, a] x [0, b] in the plane z = 0 meshed with nx x ny cells,
/// each cut into two triangles (the diagonal alternating from cell to cell, so
/// the mesh has no preferred direction), counter-clockwise seen from +z: the
/// triangle meshes of the membrane and bending-spring tests. `distort` moves
/// every interior node by a fixed pseudo-random offset of up to that fraction
/// of a cell, for patch tests on irregular meshes.

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "framework/math/Types.h"

#include "support/MeshText.h"

namespace flexgraph::test {

struct TriangleSheet {
    int nx = 1, ny = 1;
    std::vector<Vec3> points;
    std::vector<std::array<int, 3>> triangles;

    int node(int i, int j) const { return i + (nx + 1) * j; }

    static std::string text(const std::vector<Vec3>& p) { return pointsText(p); }
    std::string positionText() const { return pointsText(points); }
    std::string trianglesText() const { return elementsText(triangles); }
    /// The cells as quads (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1), counter-clockwise.
    std::string quadsText() const {
        std::string s;
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                s += std::to_string(node(i, j)) + " " + std::to_string(node(i + 1, j)) + " " +
                     std::to_string(node(i + 1, j + 1)) + " " + std::to_string(node(i, j + 1)) + "  ";
        return s;
    }
    /// The points mapped by x -> map(x).
    template <class Map>
    std::vector<Vec3> mapped(Map map) const {
        std::vector<Vec3> out;
        for (const Vec3& x : points)
            out.push_back(map(x));
        return out;
    }
    bool onBoundary(int n) const {
        const int i = n % (nx + 1), j = n / (nx + 1);
        return i == 0 || j == 0 || i == nx || j == ny;
    }
};

inline TriangleSheet triangleSheet(int nx, int ny, double a, double b, double distort = 0) {
    TriangleSheet s{nx, ny, {}, {}};
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            Vec3 p(a * i / nx, b * j / ny, 0);
            if (distort > 0 && i > 0 && j > 0 && i < nx && j < ny) {
                // A fixed, irregular offset per node (no random generator: the same mesh everywhere).
                p.x() += distort * (a / nx) * std::sin(12.9898 * i + 78.233 * j);
                p.y() += distort * (b / ny) * std::cos(39.3468 * i + 11.135 * j);
            }
            s.points.push_back(p);
        }
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int n00 = s.node(i, j), n10 = s.node(i + 1, j), n01 = s.node(i, j + 1), n11 = s.node(i + 1, j + 1);
            if ((i + j) % 2 == 0) {
                s.triangles.push_back({n00, n10, n11});
                s.triangles.push_back({n00, n11, n01});
            } else {
                s.triangles.push_back({n00, n10, n01});
                s.triangles.push_back({n10, n11, n01});
            }
        }
    return s;
}

} // namespace flexgraph::test
