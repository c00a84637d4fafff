#pragma once
/// The consistent mass of the trilinear 8-node hexahedron (HexahedronShape.h):
///   M_ab = rho * integral of N_a N_b dV        (kg, per direction)
/// by 2 x 2 x 2 Gauss points, exact on parallelepipeds (N_a N_b det J has
/// degree 2 in each natural coordinate there). The 24 x 24 matrix on corner
/// displacements is M (x) I3. On a box of volume V it is the closed form
/// rho V / 216 (A (x) A (x) A), A = [[2, 1], [1, 2]] in each axis's corner
/// pair: rho V / 27 on the diagonal, each row summing to rho V / 8.
/// Row-sum lumping gives m_a = rho * integral of N_a dV (partition of unity).

#include <Eigen/Core>

#include "components/fem/HexahedronShape.h"

namespace flexgraph::fem::hex {

using Mat8 = Eigen::Matrix<double, 8, 8>;
using Vec8 = Eigen::Matrix<double, 8, 1>;

/// N_a(xi), the eight shape functions at the natural point xi.
Vec8 shapeValues(const Vec3& xi);

/// M for corners `rest` (m) and density (kg/m^3).
Mat8 consistentMass(const Nodes& rest, double density);

} // namespace flexgraph::fem::hex
