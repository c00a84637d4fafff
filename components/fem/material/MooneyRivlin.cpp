#include "components/fem/material/MooneyRivlin.h"

#include <cmath>
#include <limits>

#include "components/fem/material/MaterialParameters.h"

namespace flexgraph::fem {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// The invariants and factors the three functions share, for det F > 0.
struct Kinematics {
    double J, lnJ;
    double a; ///< J^-2/3
    double b; ///< J^-4/3
    double I1, I2;
    Mat3 C; ///< F^T F
    Mat3 G; ///< F^-T
    Mat3 Q; ///< dI2/dF = 2 (I1 F - F C)

    explicit Kinematics(const Mat3& F) {
        J = F.determinant();
        lnJ = std::log(J);
        const double cbrtJ = std::cbrt(J);
        a = 1 / (cbrtJ * cbrtJ);
        b = a * a;
        C.noalias() = F.transpose() * F;
        I1 = C.trace();
        I2 = 0.5 * (I1 * I1 - C.squaredNorm());
        G = F.inverse().transpose();
        Q = 2 * (I1 * F - F * C);
    }
};

} // namespace

std::string MooneyRivlin::validate(std::span<const double> p) {
    if (auto e = parameters::checkShape(name, "[c1 c2 k0] (Pa)", parameterCount, p); !e.empty())
        return e;
    if (auto e = parameters::checkAbove(name, "c1 + c2 (ParameterSet[0] + ParameterSet[1], half the shear modulus)",
                                        p[0] + p[1], 0, true, "a solid resists shear");
        !e.empty())
        return e;
    return parameters::checkAbove(name, "k0 (ParameterSet[2], bulk modulus)", p[2], 0, true,
                                  "with k0 = 0 nothing resists a change of volume");
}

MooneyRivlin MooneyRivlin::fromParameters(std::span<const double> p) {
    return MooneyRivlin{p[0], p[1], p[2]};
}

double MooneyRivlin::energy(const Mat3& F) const {
    if (!(F.determinant() > 0))
        return std::numeric_limits<double>::infinity();
    const Kinematics k(F);
    return c1 * (k.a * k.I1 - 3) + c2 * (k.b * k.I2 - 3) + 0.5 * k0 * k.lnJ * k.lnJ;
}

Mat3 MooneyRivlin::stress(const Mat3& F) const {
    if (!(F.determinant() > 0))
        return Mat3::Constant(nan);
    const Kinematics k(F);
    return c1 * k.a * (2 * F - (2.0 / 3) * k.I1 * k.G) + c2 * k.b * (k.Q - (4.0 / 3) * k.I2 * k.G) + k0 * k.lnJ * k.G;
}

Mat9 MooneyRivlin::tangent(const Mat3& F) const {
    if (!(F.determinant() > 0))
        return Mat9::Constant(nan);
    const Kinematics k(F);
    const auto f = vec(F);
    const auto g = vec(k.G);
    const auto q = vec(k.Q);
    const Mat9 T = transposedSandwich(k.G, k.G);
    const Mat9 gg = g * g.transpose();

    // dQ/dF, the second derivative of I2.
    Mat9 dQ = 4 * f * f.transpose();
    dQ.diagonal().array() += 2 * k.I1;
    dQ -= 2 * (rightProduct(k.C) + transposedSandwich(F, F) + leftProduct(F * F.transpose()));

    const Mat9 fg = f * g.transpose();
    const Mat9 qg = q * g.transpose();
    Mat9 A = (c1 * k.a) * (-(4.0 / 3) * (fg + fg.transpose()) + (4.0 / 9) * k.I1 * gg + (2.0 / 3) * k.I1 * T);
    A.diagonal().array() += 2 * c1 * k.a;
    A += (c2 * k.b) * (dQ - (4.0 / 3) * (qg + qg.transpose()) + (16.0 / 9) * k.I2 * gg + (4.0 / 3) * k.I2 * T);
    A += k0 * (gg - k.lnJ * T);
    return A;
}

} // namespace flexgraph::fem
