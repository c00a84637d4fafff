#pragma once
/// The stiffness of a heterogeneous hexahedron condensed onto its 8 corners
/// (HexahedronCompositeFEMForceFieldAndMass; Nesme, Kry, Jerabkova, Faure
/// 2009, "Preserving topology and elasticity for embedded deformable models").
///
/// The coarse hexahedron is cut into 8^L sub-cells (HexahedronSubcells.h),
/// sub-cell s an element of Young's modulus c_s E (c_s its stiffness
/// coefficient, 0 in a void). Its (2^L + 1)^3 lattice nodes move by u = P U,
/// U the corners' displacements (24), where P is
///   on the cell's boundary  the coarse trilinear field, N_a(xi) (x) I3;
///   inside                  the static (harmonic) extension of the boundary
///                           values: K_ii P_i = -K_ib P_b,
/// the multiscale finite element basis with linear boundary conditions (Hou
/// and Wu 1997). Then K = P^T K_fine P: the energy of the fine model under
/// the constrained field, exactly, so K is symmetric, positive semi-definite,
/// and zero on rigid motions (P reproduces them: a rigid field is harmonic),
/// and it reproduces affine fields (the trilinear boundary values of an
/// affine field extend to the affine field in a homogeneous cell). The
/// boundary values are the trilinear element's, so neighbouring hexahedra
/// stay conforming: an assembly of these cells is a Galerkin approximation
/// of the fine model, stiffer than it. Condensing onto the corners alone
/// (the boundary free, SOFA's first step) is not used: a fine lattice held at
/// 8 points offers no stiffness in the limit (a point load's displacement is
/// unbounded), which SOFA's masking of P only hides. A void sub-cell takes,
/// for P only, the largest coefficient of the cell (so that K_ii is
/// invertible and a void moves with the material around it); K integrates
/// the material alone.

#include <array>
#include <functional>
#include <vector>

#include "components/fem/HexahedronShape.h"

namespace flexgraph::fem::hex {

using SubCellCoefficient = std::function<double(const std::array<int, 3>&)>;

/// P of a hexahedron cut `level` times: the rows of its (2^level + 1)^3
/// lattice nodes, node (i, j, k) at i + (n + 1) (j + (n + 1) k), n = 2^level.
struct LatticeInterpolation {
    int side = 1; ///< n, sub-cells per axis
    std::vector<Eigen::Matrix<double, 3, 24>> rows;

    /// The lattice node at corner b (HexahedronShape.h's order) of sub-cell s.
    int corner(const std::array<int, 3>& s, int b) const;
};

/// P for the hexahedron with rest corners `corners` (in its rest frame),
/// sub-cell s of modulus coefficient(s) * youngModulus.
LatticeInterpolation harmonicInterpolation(const Nodes& corners, int level, const SubCellCoefficient& coefficient,
                                           double youngModulus, double poissonRatio);

/// K (N/m, node-major on the corners) of the hexahedron with rest corners
/// `corners`, cut `level` times (0: the hexahedron itself, scaled by its
/// coefficient), sub-cell s of modulus coefficient(s) * youngModulus.
Mat24 harmonicStiffness(const Nodes& corners, int level, const SubCellCoefficient& coefficient, double youngModulus,
                        double poissonRatio);

} // namespace flexgraph::fem::hex
