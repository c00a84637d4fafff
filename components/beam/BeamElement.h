#pragma once
/// One corotational beam element between two Rigid3 frames: its strains, its
/// energy, and the exact first and second derivatives of the energy along the
/// DOF increments of StateTypes.h (translations, world-frame rotation vectors).
///
/// Each node carries an element-aligned triad Lambda = R Q, where R is the
/// node's orientation and Q = R0^T E0 a constant offset that maps the node's
/// rest frame onto the element's rest frame E0 (first axis along the rest
/// chord). At rest both triads equal E0, whatever the node frames are, so a
/// curved rest shape (a ring) is stress-free. With d = x_b - x_a, l = |d|,
/// n = d / l and a_k, b_k the axes of the two triads, the strains are
///   s0 = l - L0                              axial stretch (m)
///   s1 = 2 (a3.b2 - a2.b3) / (1 + tr(Lambda_a^T Lambda_b))   twist
///   s2,3 = 2 (n.a2, n.a3) / (1 + n.a1)       chord-relative rotation of end a
///   s4,5 = 2 (n.b2, n.b3) / (1 + n.b1)       chord-relative rotation of end b
/// Each rotation strain is 2 tan(psi / 2) times a direction: psi is the angle
/// between an end's axis and the chord (bending), or the relative rotation of
/// the ends (twist; its component along the axis). They equal psi to second
/// order and grow without bound as psi nears a half turn, so no folded state
/// has low energy. The energy is E = 1/2 s^T C s with
///   C00 = E A / L0, C11 = G J / L0,
///   C22 = C33 = C44 = C55 = c1 = (4 + phi) E I / (L0 (1 + phi)),
///   C24 = C35 = c2 = (2 - phi) E I / (L0 (1 + phi)),
/// phi = 12 E I / (kappa G A L0^2) for Timoshenko, 0 for Euler-Bernoulli.
/// For small rotations this is exactly the linear (Timoshenko) beam element:
/// the symmetric bending mode (s4 - s2) has stiffness E I / L0, the
/// antisymmetric one ((s2 + s4) / 2) 12 E I / (L0 (1 + phi)). Every strain is
/// made of dot products of vectors that turn together under a rigid motion, so
/// the energy and force vanish exactly under any rigid motion of the rest shape.
///
/// Derivatives go through nine primitive scalars p (l, n.a_k, n.b_k,
/// a3.b2 - a2.b3, tr): g = (dp/dq)^T tau with tau = (ds/dp)^T C s, and
/// H = J^T C J + sum_i sigma_i d2 s_i/dp2 (in dp/dq) + sum_m tau_m d2 p_m/dq2.

#include <Eigen/Core>

#include "framework/math/Types.h"

namespace flexgraph::beam {

using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

/// The cross-section and material of a beam (SI), and the derived constants.
struct Section {
    double youngModulus = 0; ///< E (Pa)
    double poissonRatio = 0; ///< nu
    double radius = 0;       ///< outer radius r (m)
    double radiusInner = 0;  ///< inner radius r_i (m), 0 for a solid section
    bool shear = false;      ///< Timoshenko (true) or Euler-Bernoulli (false)

    double area() const;         ///< A = pi (r^2 - r_i^2) (m^2)
    double secondMoment() const; ///< I = pi (r^4 - r_i^4) / 4 (m^4)
    double polarMoment() const;  ///< J = 2 I (m^4)
    double shearModulus() const; ///< G = E / (2 (1 + nu)) (Pa)
    /// Cowper's shear coefficient of an annulus, m = r_i / r:
    /// kappa = 6 (1 + nu) (1 + m^2)^2 / ((7 + 6 nu) (1 + m^2)^2 + (20 + 12 nu) m^2).
    double shearCoefficient() const;
};

/// The constant data of one element, computed at init.
struct Element {
    Index a = 0, b = 0;
    double restLength = 0;   ///< L0 (m)
    Mat3 offsetA, offsetB;   ///< Q_a, Q_b: node rest frame -> element rest frame
    double axial = 0;        ///< E A / L0 (N/m)
    double torsion = 0;      ///< G J / L0 (N m)
    double bendDiagonal = 0; ///< c1 (N m)
    double bendCross = 0;    ///< c2 (N m)
};

/// Builds an element from its rest frames; throws ComponentError on a zero length.
Element makeElement(Index a, Index b, const Rigid3& restA, const Rigid3& restB, const Section& section);

/// The energy (J), or ForceField::invalidEnergy at the states where it is
/// undefined: a zero length, an end turned exactly a half turn from the chord,
/// or ends turned exactly a half turn from each other.
double energy(const Element& e, const Rigid3& xa, const Rigid3& xb);

/// The symmetric Hessian of an element's energy along (dx_a, dphi_a, dx_b,
/// dphi_b), held as its six distinct 3x3 blocks: only d = x_b - x_a enters,
/// so the (x_a, x_a) block is xx, (x_a, x_b) is -xx, (phi_a, x_a) is -ax, ...
struct Hessian {
    Mat3 xx; ///< (x_b, x_b) (N/m)
    Mat3 ax; ///< (phi_a, x_b) (N)
    Mat3 bx; ///< (phi_b, x_b) (N)
    Mat3 aa; ///< (phi_a, phi_a) (N m)
    Mat3 bb; ///< (phi_b, phi_b) (N m)
    Mat3 ab; ///< (phi_a, phi_b) (N m)
    /// The 12 x 12 matrix.
    Mat12 full() const;
};

/// The energy and its gradient g = dE/d(dx_a, dphi_a, dx_b, dphi_b) (N, N m);
/// with `hessian`, also the symmetric Hessian along the same increments.
double evaluate(const Element& e, const Rigid3& xa, const Rigid3& xb, Vec12& gradient, Hessian* hessian);

} // namespace flexgraph::beam
