#pragma once
/// One element of SOFA's HexahedronFEMForceField, given an energy.
///
/// SOFA's force on the corners x (3 x 8) is f = -Q K u with
///   u = Q(x)^T (x - c) - p0        (24, the corotated displacement),
/// Q the element's frame (HexahedronFrame.h; the identity for `small`), c the
/// corners' centroid, p0 the rest corners about their centroid in the rest
/// frame, and K (N/m) the linear-elastic stiffness of the trilinear element
/// integrated on p0 (HexahedronShape.h). (SOFA does not subtract centroids;
/// K annihilates translations, so this changes nothing but round-off.)
///
/// Here the element has the energy E(x) = 1/2 u^T K u (J), and its force is
/// -dE/dx exactly, dQ/dx included:
///   dE/dx = Q K u + (dM/dx)^T G,  G_m = sum_i (K u)_i . (dQ/dM_m^T (x_i - c)),
/// M the averaged edge matrix. The second term is what SOFA leaves out. With
/// dQ = Q [w]x it equals (dw/dx)^T sum_i (K u)_i x u_i: K u exerts no moment
/// about the rest corners (K annihilates infinitesimal rotations of p0), so
/// the term is quadratic in u. The force is SOFA's where u = 0 (rest and
/// rigid motions) and differs from it by O(|u|^2) otherwise, a relative
/// O(strain) difference (tests/verification/test_hexahedron_fem.cpp
/// measures it). The Hessian is exact as well (the frame's second
/// derivatives included); it is symmetric but not positive semi-definite far
/// from rest.

#include "components/fem/HexahedronFrame.h"
#include "components/fem/HexahedronShape.h"

namespace flexgraph::fem::hex {

enum class HexahedronMethod { Small, Large, Polar };

class CorotatedHexahedron {
public:
    /// The element at rest corners `rest` (m), Young's modulus (Pa) and
    /// Poisson's ratio. The rest shape must have a defined frame.
    CorotatedHexahedron(HexahedronMethod method, const Nodes& rest, double youngModulus, double poissonRatio);
    /// The element whose stiffness K (N/m) is `stiffnessOn(p0)`, given p0,
    /// the rest corners about their centroid in the rest frame: how SOFA's
    /// non-uniform hexahedra take the stiffness of their finer cells.
    template <class StiffnessOn>
    CorotatedHexahedron(HexahedronMethod method, const Nodes& rest, StiffnessOn&& stiffnessOn)
        : method_(method)
        , rest_(restInFrame(method, rest))
        , stiffness_(stiffnessOn(static_cast<const Nodes&>(rest_))) {}

    /// Whether the frame is defined at x (polar: det M > 0); where it is not,
    /// the energy is infinite.
    bool defined(const Nodes& x) const;

    double energy(const Nodes& x) const;
    /// E(x), and dE/dx (node-major) in `gradient`; `gradient` is unspecified when E is infinite.
    double energyAndGradient(const Nodes& x, Vec24& gradient) const;
    /// d2E/dx2 (N/m); zero where the frame is undefined.
    void hessian(const Nodes& x, Mat24& hessian) const;

    /// SOFA's force -Q K u, for comparison with -dE/dx.
    Vec24 sofaForce(const Nodes& x) const;
    /// The engineering strain B(p0) u at natural point xi, in the rest frame.
    Vec6 corotatedStrain(const Nodes& x, const Vec3& xi) const;

    const Mat24& stiffness() const { return stiffness_; }
    /// Q at x (the identity for small).
    Mat3 rotation(const Nodes& x) const;

    /// p0 (m).
    const Nodes& centredRest() const { return rest_; }

private:
    static FrameMethod frameMethodOf(HexahedronMethod method) {
        return method == HexahedronMethod::Polar ? FrameMethod::Polar : FrameMethod::Large;
    }
    FrameMethod frameMethod() const { return frameMethodOf(method_); }
    static Nodes restInFrame(HexahedronMethod method, const Nodes& rest);

    HexahedronMethod method_;
    Nodes rest_;      ///< p0: rest corners about their centroid, in the rest frame (m)
    Mat24 stiffness_; ///< K on p0 (N/m)
};

} // namespace flexgraph::fem::hex
