#pragma once
/// A box [0, size] meshed with nx x ny x nz trilinear hexahedra in SOFA's
/// corner order (components/fem/HexahedronShape.h), optionally distorted:
/// the hexahedral meshes of the HexahedronFEMForceField tests (derivatives,
/// patch test, cantilever, CalculiX). Interior nodes are moved by a fixed
/// pseudo-random fraction of the cell size (a smooth function of the node's
/// grid indices, so runs are identical), which keeps every cell convex for
/// fractions below about 0.25; boundary nodes move only within their faces.

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "framework/math/Types.h"

#include "support/MeshText.h"

namespace flexgraph::test {

struct HexBox {
    int nx = 1, ny = 1, nz = 1;
    std::vector<Vec3> points;
    std::vector<std::array<int, 8>> hexahedra;

    int node(int i, int j, int k) const { return i + (nx + 1) * (j + (ny + 1) * k); }

    std::string positionText() const { return pointsText(points); }
    std::string hexahedraText() const { return elementsText(hexahedra); }
    /// Indices of the points with coordinate `axis` equal to `value`.
    std::vector<int> pointsOn(int axis, double value) const { return test::pointsOn(points, axis, value); }
    /// Whether point p lies inside the box (on no face).
    bool interior(int p) const {
        const int i = p % (nx + 1), j = (p / (nx + 1)) % (ny + 1), k = p / ((nx + 1) * (ny + 1));
        return i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz;
    }
};

inline HexBox hexBox(int nx, int ny, int nz, const Vec3& size, double distortion = 0) {
    HexBox box{nx, ny, nz, {}, {}};
    const Vec3 cell(size.x() / nx, size.y() / ny, size.z() / nz);
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) {
                Vec3 x(cell.x() * i, cell.y() * j, cell.z() * k);
                const Vec3 shift(std::sin(1.7 * i + 2.3 * j + 0.9 * k), std::sin(0.8 * i + 1.9 * j + 2.9 * k + 1),
                                 std::sin(2.6 * i + 0.7 * j + 1.3 * k + 2));
                const bool inside[3] = {i > 0 && i<nx, j> 0 && j<ny, k> 0 && k < nz};
                for (int a = 0; a < 3; ++a)
                    if (inside[a])
                        x[a] += distortion * cell[a] * shift[a];
                box.points.push_back(x);
            }
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                box.hexahedra.push_back({box.node(i, j, k), box.node(i + 1, j, k), box.node(i + 1, j + 1, k),
                                         box.node(i, j + 1, k), box.node(i, j, k + 1), box.node(i + 1, j, k + 1),
                                         box.node(i + 1, j + 1, k + 1), box.node(i, j + 1, k + 1)});
    return box;
}

} // namespace flexgraph::test
