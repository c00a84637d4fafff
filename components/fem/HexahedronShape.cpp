#include "components/fem/HexahedronShape.h"

#include <algorithm>
#include <cmath>

namespace flexgraph::fem::hex {

Vec3 cornerSign(int a) {
    static constexpr int x[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
    static constexpr int y[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
    static constexpr int z[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
    return Vec3(x[a], y[a], z[a]);
}

ShapeGradients naturalGradients(const Vec3& xi) {
    ShapeGradients g;
    for (int a = 0; a < 8; ++a) {
        const Vec3 s = cornerSign(a);
        const Vec3 f = (Vec3::Ones() + s.cwiseProduct(xi)); // the three linear factors of N_a
        g(a, 0) = s.x() * f.y() * f.z() / 8;
        g(a, 1) = f.x() * s.y() * f.z() / 8;
        g(a, 2) = f.x() * f.y() * s.z() / 8;
    }
    return g;
}

Mat3 jacobian(const Nodes& x, const Vec3& xi) {
    return x * naturalGradients(xi);
}

const std::array<Vec3, 8>& gaussPoints() {
    static const std::array<Vec3, 8> points = [] {
        std::array<Vec3, 8> p;
        const double g = 1 / std::sqrt(3.0);
        for (int a = 0; a < 8; ++a)
            p[a] = g * cornerSign(a);
        return p;
    }();
    return points;
}

Mat6 isotropicElasticity(double youngModulus, double poissonRatio) {
    const double nu = poissonRatio;
    const double lambda = youngModulus * nu / ((1 + nu) * (1 - 2 * nu));
    const double mu = youngModulus / (2 * (1 + nu));
    Mat6 c = Mat6::Zero();
    c.topLeftCorner<3, 3>().setConstant(lambda);
    c.topLeftCorner<3, 3>().diagonal().array() += 2 * mu;
    c.bottomRightCorner<3, 3>().diagonal().setConstant(mu);
    return c;
}

StrainMap strainMap(const Nodes& x, const Vec3& xi, double& detJ) {
    const ShapeGradients natural = naturalGradients(xi);
    const Mat3 j = x * natural;
    detJ = j.determinant();
    const ShapeGradients g = natural * j.inverse(); // dN_a/dX_k
    StrainMap b = StrainMap::Zero();
    for (int a = 0; a < 8; ++a) {
        const int c = 3 * a;
        b(0, c) = g(a, 0);
        b(1, c + 1) = g(a, 1);
        b(2, c + 2) = g(a, 2);
        b(3, c) = g(a, 1), b(3, c + 1) = g(a, 0);     // gamma_xy
        b(4, c + 1) = g(a, 2), b(4, c + 2) = g(a, 1); // gamma_yz
        b(5, c) = g(a, 2), b(5, c + 2) = g(a, 0);     // gamma_zx
    }
    return b;
}

Mat24 linearStiffness(const Nodes& rest, double youngModulus, double poissonRatio) {
    const Mat6 c = isotropicElasticity(youngModulus, poissonRatio);
    Mat24 k = Mat24::Zero();
    for (const Vec3& xi : gaussPoints()) {
        double detJ = 0;
        const StrainMap b = strainMap(rest, xi, detJ);
        k.noalias() += b.transpose() * (detJ * c) * b;
    }
    return 0.5 * (k + k.transpose()); // exactly symmetric, so that assembled matrices are too
}

double smallestJacobian(const Nodes& x) {
    double smallest = jacobian(x, Vec3::Zero()).determinant();
    for (int a = 0; a < 8; ++a)
        smallest = std::min(smallest, jacobian(x, cornerSign(a)).determinant());
    return smallest;
}

} // namespace flexgraph::fem::hex
