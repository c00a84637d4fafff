#include "components/fem/HarmonicCondensation.h"

#include <algorithm>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "components/fem/HexahedronSubcells.h"
#include "framework/core/Error.h"

namespace flexgraph::fem::hex {

namespace {

using Interpolation = Eigen::Matrix<double, 3, 24>; ///< one lattice node's rows of P

/// The lattice of one coarse hexahedron: nodes (i, j, k), 0 <= i, j, k <= side.
struct Lattice {
    int side = 1;
    int nodes() const { return (side + 1) * (side + 1) * (side + 1); }
    int node(int i, int j, int k) const { return i + (side + 1) * (j + (side + 1) * k); }
    bool onBoundary(int i, int j, int k) const {
        return i == 0 || j == 0 || k == 0 || i == side || j == side || k == side;
    }
    /// The lattice node at corner b of sub-cell (i, j, k).
    int corner(const std::array<int, 3>& cell, int b) const {
        const Vec3 s = cornerSign(b);
        return node(cell[0] + int(s[0] > 0), cell[1] + int(s[1] > 0), cell[2] + int(s[2] > 0));
    }
};

/// The trilinear rows N_a(xi) (x) I3 of lattice node (i, j, k).
Interpolation trilinearRows(const Lattice& lattice, int i, int j, int k) {
    const Vec3 xi(-1 + 2.0 * i / lattice.side, -1 + 2.0 * j / lattice.side, -1 + 2.0 * k / lattice.side);
    const Vec8 n = shapeValues(xi);
    Interpolation rows = Interpolation::Zero();
    for (int a = 0; a < 8; ++a)
        rows.block<3, 3>(0, 3 * a).diagonal().setConstant(n[a]);
    return rows;
}

struct SubCell {
    std::array<int, 3> index;
    std::array<int, 8> nodes; ///< lattice nodes of its corners
    double coefficient;
    Mat24 stiffness; ///< unit coefficient (N/m)
};

std::vector<SubCell> subCells(const Nodes& corners, int level, const Lattice& lattice,
                              const std::function<double(const std::array<int, 3>&)>& coefficient, double youngModulus,
                              double poissonRatio) {
    std::vector<SubCell> cells;
    for (int k = 0; k < lattice.side; ++k)
        for (int j = 0; j < lattice.side; ++j)
            for (int i = 0; i < lattice.side; ++i) {
                SubCell s{{i, j, k}, {}, coefficient({i, j, k}), Mat24::Zero()};
                for (int b = 0; b < 8; ++b)
                    s.nodes[b] = lattice.corner(s.index, b);
                const Nodes x = subCellCorners(corners, subCellInterpolation(level, s.index));
                s.stiffness = linearStiffness(x, youngModulus, poissonRatio);
                cells.push_back(s);
            }
    return cells;
}

/// P for every lattice node: trilinear on the boundary, harmonic inside.
std::vector<Interpolation> harmonicInterpolation(const Lattice& lattice, const std::vector<SubCell>& cells) {
    const int count = lattice.nodes();
    std::vector<Interpolation> p(count, Interpolation::Zero());
    std::vector<int> interior(count, -1); // node -> its number among the interior nodes
    int inner = 0;
    for (int k = 0; k <= lattice.side; ++k)
        for (int j = 0; j <= lattice.side; ++j)
            for (int i = 0; i <= lattice.side; ++i) {
                const int n = lattice.node(i, j, k);
                if (lattice.onBoundary(i, j, k))
                    p[n] = trilinearRows(lattice, i, j, k);
                else
                    interior[n] = inner++;
            }
    if (inner == 0)
        return p;
    double fill = 0; // a void's coefficient, for P only
    for (const SubCell& s : cells)
        fill = std::max(fill, s.coefficient);
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(3 * inner, 24); // -K_ib P_b
    for (const SubCell& s : cells) {
        const double c = s.coefficient > 0 ? s.coefficient : fill;
        for (int r = 0; r < 8; ++r) {
            const int row = interior[s.nodes[r]];
            if (row < 0)
                continue;
            for (int q = 0; q < 8; ++q) {
                const Mat3 block = c * s.stiffness.block<3, 3>(3 * r, 3 * q);
                if (const int col = interior[s.nodes[q]]; col >= 0) {
                    for (int a = 0; a < 3; ++a)
                        for (int b = 0; b < 3; ++b)
                            triplets.emplace_back(3 * row + a, 3 * col + b, block(a, b));
                } else {
                    rhs.middleRows<3>(3 * row) -= block * p[s.nodes[q]];
                }
            }
        }
    }
    Eigen::SparseMatrix<double> kii(3 * inner, 3 * inner);
    kii.setFromTriplets(triplets.begin(), triplets.end()); // sums duplicates in a fixed order
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor(kii);
    if (factor.info() != Eigen::Success)
        throw ComponentError("the sub-cells' stiffness could not be factorised (a hexahedron without material?)");
    const Eigen::MatrixXd solution = factor.solve(rhs);
    for (int n = 0; n < count; ++n)
        if (interior[n] >= 0)
            p[n] = solution.middleRows<3>(3 * interior[n]);
    return p;
}

} // namespace

int LatticeInterpolation::corner(const std::array<int, 3>& s, int b) const {
    return Lattice{side}.corner(s, b);
}

LatticeInterpolation harmonicInterpolation(const Nodes& corners, int level, const SubCellCoefficient& coefficient,
                                           double youngModulus, double poissonRatio) {
    const Lattice lattice{1 << level};
    const std::vector<SubCell> cells = subCells(corners, level, lattice, coefficient, youngModulus, poissonRatio);
    return {lattice.side, harmonicInterpolation(lattice, cells)};
}

Mat24 harmonicStiffness(const Nodes& corners, int level, const SubCellCoefficient& coefficient, double youngModulus,
                        double poissonRatio) {
    const Lattice lattice{1 << level};
    const std::vector<SubCell> cells = subCells(corners, level, lattice, coefficient, youngModulus, poissonRatio);
    const std::vector<Interpolation> p = harmonicInterpolation(lattice, cells);
    Mat24 k = Mat24::Zero();
    for (const SubCell& s : cells) {
        if (s.coefficient == 0)
            continue;
        Mat24 rows; // the sub-cell's corners' rows of P
        for (int b = 0; b < 8; ++b)
            rows.middleRows<3>(3 * b) = p[s.nodes[b]];
        k.noalias() += s.coefficient * (rows.transpose() * s.stiffness * rows);
    }
    return 0.5 * (k + k.transpose());
}

} // namespace flexgraph::fem::hex
