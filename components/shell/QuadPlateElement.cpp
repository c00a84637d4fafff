#include "components/shell/QuadPlateElement.h"

#include "components/shell/PlaneElasticity.h"

namespace flexgraph::shell::quad {

namespace {

using Mat8 = Eigen::Matrix<double, 8, 8>;

/// t int B^T C B dA on the in-plane displacements (u_0, v_0, ..., u_3, v_3).
Mat8 membraneStiffness(const RestQuad& quad, const PlaneElasticity& elasticity, double thickness) {
    Eigen::Matrix3d c;
    const double normal = 2 * elasticity.mu + elasticity.lambda; // E / (1 - nu^2)
    c << normal, elasticity.lambda, 0, elasticity.lambda, normal, 0, 0, 0, elasticity.mu;
    Mat8 k = Mat8::Zero();
    for (const auto& [xi, eta] : kGaussPoints) {
        double detJ = 0;
        const Mat24 g = planeGradients(quad, xi, eta, detJ);
        Eigen::Matrix<double, 3, 8> b = Eigen::Matrix<double, 3, 8>::Zero();
        for (int a = 0; a < 4; ++a) {
            b(0, 2 * a) = g(0, a);
            b(1, 2 * a + 1) = g(1, a);
            b(2, 2 * a) = g(1, a);
            b(2, 2 * a + 1) = g(0, a);
        }
        k += (thickness * detJ) * (b.transpose() * c * b);
    }
    return k;
}

/// k G t |grad w|^2 at the centre, times its weight 4, on (w_0, ..., w_3).
Mat4 shearStiffness(const RestQuad& quad, const PlaneElasticity& elasticity, double thickness) {
    double detJ = 0;
    const Mat24 g = planeGradients(quad, 0, 0, detJ);
    return (4 * detJ * kShearCorrection * elasticity.mu * thickness) * (g.transpose() * g);
}

} // namespace

Mat12 plateStiffness(const RestQuad& quad, double young, double poisson, double thickness, const std::string& where) {
    const PlaneElasticity elasticity = PlaneElasticity::fromYoungPoisson(young, poisson, false, where);
    const Mat8 membrane = membraneStiffness(quad, elasticity, thickness);
    const Mat4 shear = shearStiffness(quad, elasticity, thickness);
    Mat12 plane = Mat12::Zero(); // node blocks (u, v, w) in the rest frame
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
            plane.block<2, 2>(3 * a, 3 * b) = membrane.block<2, 2>(2 * a, 2 * b);
            plane(3 * a + 2, 3 * b + 2) = shear(a, b);
        }
    Mat12 rotation = Mat12::Zero(); // T: world displacements to the frame's
    for (int a = 0; a < 4; ++a)
        rotation.block<3, 3>(3 * a, 3 * a) = quad.frame;
    return rotation.transpose() * plane * rotation;
}

} // namespace flexgraph::shell::quad
