#include "components/shell/BilinearQuad.h"

#include <Eigen/LU>

#include "framework/core/Error.h"
#include "framework/core/Text.h"
#include "framework/mechanics/IndexCheck.h"

namespace flexgraph::shell::quad {

namespace {

constexpr std::array<double, 4> kCornerXi{-1, 1, 1, -1};
constexpr std::array<double, 4> kCornerEta{-1, -1, 1, 1};

std::string quadName(const Quad& q, std::size_t index) {
    return "quad " + std::to_string(index) + " (nodes " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " +
           std::to_string(q[2]) + " " + std::to_string(q[3]) + ")";
}

} // namespace

Vec4 shapeValues(double xi, double eta) {
    Vec4 n;
    for (int a = 0; a < 4; ++a)
        n[a] = 0.25 * (1 + kCornerXi[a] * xi) * (1 + kCornerEta[a] * eta);
    return n;
}

Mat24 naturalGradients(double xi, double eta) {
    Mat24 g;
    for (int a = 0; a < 4; ++a) {
        g(0, a) = 0.25 * kCornerXi[a] * (1 + kCornerEta[a] * eta);
        g(1, a) = 0.25 * kCornerEta[a] * (1 + kCornerXi[a] * xi);
    }
    return g;
}

RestQuad makeRestQuad(const Quad& q, std::size_t index, const std::vector<Vec3>& rest, const std::string& stateName) {
    for (Index v : q)
        if (!indexBelow(v, rest.size()))
            throw ComponentError(quadName(q, index) + " uses point " + std::to_string(v) + ", but " + stateName +
                                 " has " + std::to_string(rest.size()));
    const Vec3 x0 = rest[q[0]];
    const Vec3 normal = (rest[q[2]] - x0).cross(rest[q[3]] - rest[q[1]]);
    const Vec3 side = rest[q[1]] - x0;
    const double scale = (rest[q[2]] - x0).norm() * (rest[q[3]] - rest[q[1]]).norm();
    if (!(normal.norm() > 1e-12 * scale) || !normal.allFinite())
        throw ComponentError(quadName(q, index) + " is degenerate in the rest shape: its diagonals are parallel");
    RestQuad r;
    const Vec3 n = normal.normalized();
    const Vec3 t1 = (side - n * n.dot(side)).normalized();
    r.frame.row(0) = t1.transpose();
    r.frame.row(1) = n.cross(t1).transpose();
    r.frame.row(2) = n.transpose();
    for (int a = 0; a < 4; ++a)
        r.corners.col(a) = (r.frame * (rest[q[a]] - x0)).head<2>();
    // det J is bilinear in (xi, eta): > 0 at the four corners means > 0 throughout.
    for (int a = 0; a < 4; ++a) {
        const Eigen::Matrix2d jacobian = r.corners * naturalGradients(kCornerXi[a], kCornerEta[a]).transpose();
        if (!(jacobian.determinant() > 1e-12 * scale))
            throw ComponentError(quadName(q, index) + " is not convex in the rest shape (det J " +
                                 text::formatDouble(jacobian.determinant()) + " at corner " + std::to_string(a) +
                                 "): its vertices are not in cyclic order, or it folds over itself");
    }
    return r;
}

Mat24 planeGradients(const RestQuad& quad, double xi, double eta, double& detJ) {
    const Mat24 natural = naturalGradients(xi, eta);
    const Eigen::Matrix2d jacobian = quad.corners * natural.transpose(); // J(i, k) = dx_i / dxi_k
    detJ = jacobian.determinant();
    return jacobian.transpose().inverse() * natural;
}

Mat4 consistentMass(const std::array<Vec3, 4>& corners) {
    Mat4 m = Mat4::Zero();
    for (const auto& [xi, eta] : kGaussPoints) {
        const Mat24 natural = naturalGradients(xi, eta);
        Vec3 dxi = Vec3::Zero(), deta = Vec3::Zero();
        for (int a = 0; a < 4; ++a) {
            dxi += natural(0, a) * corners[a];
            deta += natural(1, a) * corners[a];
        }
        const Vec4 n = shapeValues(xi, eta);
        m += dxi.cross(deta).norm() * (n * n.transpose());
    }
    return m;
}

} // namespace flexgraph::shell::quad
