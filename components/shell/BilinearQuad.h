#pragma once
/// The 4-node bilinear quadrilateral of a surface mesh, in its rest plane.
///
/// Natural coordinates (xi, eta) in [-1, 1]^2 and shape functions
///   N_a = (1 + xi_a xi)(1 + eta_a eta) / 4,
/// corners a = 0..3 at (-1, -1), (1, -1), (1, 1), (-1, 1): a quad's vertices
/// in cyclic order (VTK's, Gmsh's and SOFA's).
///
/// The rest plane has orthonormal axes t1, t2 and normal n:
///   n along the diagonals' cross product (X2 - X0) x (X3 - X1),
///   t1 along X1 - X0 projected on that plane, t2 = n x t1.
/// A warped quad is measured in its projection on that plane.
/// In it, the rest corners p_a (m) map (xi, eta) to the plane by
///   J = sum_a p_a (dN_a/dxi, dN_a/deta)   (2 x 2, det J > 0),
/// and dN_a/dx = J^-T dN_a/dxi.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/math/Types.h"

namespace flexgraph::shell::quad {

using Mat24 = Eigen::Matrix<double, 2, 4>; ///< a row per plane axis, a column per corner
using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;

/// +-1/sqrt(3): the 2 x 2 Gauss points, each of weight 1.
inline constexpr double kGauss = 0.57735026918962576;
inline constexpr std::array<std::array<double, 2>, 4> kGaussPoints{
    {{-kGauss, -kGauss}, {kGauss, -kGauss}, {kGauss, kGauss}, {-kGauss, kGauss}}};

struct RestQuad {
    Mat3 frame = Mat3::Zero(); ///< rows t1, t2, n: world to plane coordinates
    Mat24 corners;             ///< p_a, the rest corners in the plane (m), X0 at the origin
};

/// N_a(xi, eta).
Vec4 shapeValues(double xi, double eta);
/// dN_a/dxi (row 0) and dN_a/deta (row 1) at (xi, eta).
Mat24 naturalGradients(double xi, double eta);

/// The rest quad `index` at the points `rest` (of the state `stateName`).
/// Throws ComponentError naming the quad when a vertex is not a point of the
/// state, or when the quad is degenerate, self-crossing or not convex: det J
/// not > 0 at one of its corners.
RestQuad makeRestQuad(const Quad& q, std::size_t index, const std::vector<Vec3>& rest, const std::string& stateName);

/// dN_a/dx in the plane (row per axis) at (xi, eta); `detJ` gets det J (m^2
/// per unit natural area).
Mat24 planeGradients(const RestQuad& quad, double xi, double eta, double& detJ);

/// M_ab = integral of N_a N_b dA over the quad's own (possibly warped)
/// surface, dA = |dx/dxi x dx/deta| dxi deta, by 2 x 2 Gauss points: exact on
/// a parallelogram. Its entries sum to the area (m^2).
Mat4 consistentMass(const std::array<Vec3, 4>& corners);

} // namespace flexgraph::shell::quad
