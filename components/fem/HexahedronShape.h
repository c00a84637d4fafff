#pragma once
/// The trilinear 8-node hexahedron (SOFA's HexahedronFEMForceField and
/// CalculiX's C3D8 share its corner order). Corner a sits at the natural
/// coordinates s_a in {-1, 1}^3,
///     0 (-,-,-)  1 (+,-,-)  2 (+,+,-)  3 (-,+,-)
///     4 (-,-,+)  5 (+,-,+)  6 (+,+,+)  7 (-,+,+),
/// with N_a(xi) = prod_k (1 + s_ak xi_k) / 8. The linear-elastic stiffness is
/// integrated with 2 x 2 x 2 Gauss points (full integration, as SOFA and C3D8
/// do), exact for the trilinear element on parallelepipeds.

#include <array>

#include <Eigen/Core>

#include "framework/math/Types.h"

namespace flexgraph::fem::hex {

using Nodes = Eigen::Matrix<double, 3, 8>; ///< the corners' positions as columns (m)
using Mat24 = Eigen::Matrix<double, 24, 24>;
using Vec24 = Eigen::Matrix<double, 24, 1>;
using StrainMap = Eigen::Matrix<double, 6, 24>;
using ShapeGradients = Eigen::Matrix<double, 8, 3>;

/// s_a, the natural coordinates of corner a.
Vec3 cornerSign(int a);

/// dN_a/dxi_k at the natural point xi (row a, column k).
ShapeGradients naturalGradients(const Vec3& xi);

/// J = dX/dxi at xi for corners x (columns: dX/dxi_k).
Mat3 jacobian(const Nodes& x, const Vec3& xi);

/// The 8 Gauss points (+-1/sqrt(3))^3, each of weight 1.
const std::array<Vec3, 8>& gaussPoints();

/// The isotropic Hooke matrix (Pa) on engineering strains in SOFA's order
/// (xx, yy, zz, xy, yz, zx), shear terms gamma = 2 eps.
Mat6 isotropicElasticity(double youngModulus, double poissonRatio);

/// The strain map B (1/m) at xi: engineering strain = B u for corner
/// displacements u (node-major, 24). detJ receives det(dX/dxi).
StrainMap strainMap(const Nodes& x, const Vec3& xi, double& detJ);

/// K = sum over the Gauss points of B^T C B det J (N/m), for the element at
/// rest positions `rest`.
Mat24 linearStiffness(const Nodes& rest, double youngModulus, double poissonRatio);

/// The smallest det(dX/dxi) over the 8 corners and the centre (m^3 / 8 per
/// unit natural volume): positive exactly when the mapping is orientation
/// preserving at those points, the usual validity check of a hexahedron.
double smallestJacobian(const Nodes& x);

} // namespace flexgraph::fem::hex
