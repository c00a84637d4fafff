#include "components/fem/HexahedronMass.h"

namespace flexgraph::fem::hex {

Vec8 shapeValues(const Vec3& xi) {
    Vec8 n;
    for (int a = 0; a < 8; ++a)
        n[a] = (Vec3::Ones() + cornerSign(a).cwiseProduct(xi)).prod() / 8;
    return n;
}

Mat8 consistentMass(const Nodes& rest, double density) {
    Mat8 m = Mat8::Zero();
    for (const Vec3& xi : gaussPoints()) {
        const Vec8 n = shapeValues(xi);
        m.noalias() += (density * jacobian(rest, xi).determinant()) * n * n.transpose();
    }
    return 0.5 * (m + m.transpose()); // exactly symmetric, so that assembled matrices are too
}

} // namespace flexgraph::fem::hex
