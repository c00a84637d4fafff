#pragma once
/// The linear stiffness of SOFA's QuadBendingFEMForceField: a bilinear
/// Mindlin (Reissner-Mindlin) plate quad whose nodal rotations are held at
/// zero, the nodes carrying displacements only (u, v in the quad's rest plane,
/// w along its normal; BilinearQuad.h).
///
/// With the rotations theta = 0, the Mindlin energy
///   1/2 int [ t eps^T C eps  +  t^3/12 kappa^T C kappa  +  k G t |grad w - theta|^2 ] dA
/// keeps two terms:
///   membrane  t eps^T C eps, plane stress C = E / (1 - nu^2) [[1, nu, 0],
///             [nu, 1, 0], [0, 0, (1 - nu)/2]] on eps = (u_x, v_y, u_y + v_x),
///             2 x 2 Gauss points;
///   shear     k G t |grad w|^2, G = E / (2 (1 + nu)), k = 5/6 (the shear
///             correction), at the centre (one Gauss point of weight 4),
///             SOFA's selective reduced integration;
/// the bending term, a function of the rotations' gradient, vanishes. So the
/// sheet resists transverse deflection as a shear layer, not through
/// curvature: a strip of width b clamped at one end and loaded by F at the
/// other deflects w = F L / (k G t b), linear in L (a Kirchhoff plate's
/// F L^3 / (3 D b) does not apply). The one-point shear leaves each quad a
/// zero-energy hourglass mode of w, (+, -, +, -) at its corners, which
/// neighbours and fixed nodes must suppress, as in SOFA.
///
/// The energy of a quad is 1/2 u^T K u, u = x - X its corners' displacements
/// (12, world coordinates), K = T^T K_plane T with T the rest frame: linear
/// (`small`) elasticity, zero under translations, not under rotations.
/// Units: E in Pa, t in m, K in N/m.

#include <string>

#include <Eigen/Core>

#include "components/shell/BilinearQuad.h"

namespace flexgraph::shell::quad {

using Mat12 = Eigen::Matrix<double, 12, 12>;

inline constexpr double kShearCorrection = 5.0 / 6.0;

/// K (world coordinates, node blocks of 3) of the quad with rest geometry
/// `quad`, Young's modulus E > 0 (Pa), plane-stress Poisson's ratio nu in
/// (-1, 1/2] and thickness t > 0 (m). A bad E or nu throws ComponentError
/// naming `where` (e.g. "quad 3") when it is not empty.
Mat12 plateStiffness(const RestQuad& quad, double young, double poisson, double thickness,
                     const std::string& where = {});

} // namespace flexgraph::shell::quad
