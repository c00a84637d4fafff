#include "components/fem/material/ArrudaBoyce.h"

#include <array>
#include <cmath>
#include <limits>

#include "components/fem/material/MaterialParameters.h"

namespace flexgraph::fem {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double chainLinks = 8; ///< N = lambda_m^2, fixed in SOFA's material

/// alpha_i of the series, i = 1..5 (index i - 1).
constexpr std::array<double, 5> alpha{0.5, 1.0 / (20 * chainLinks), 11.0 / (1050 * chainLinks * chainLinks),
                                      19.0 / (7000 * chainLinks * chainLinks * chainLinks),
                                      519.0 / (673750 * chainLinks * chainLinks * chainLinks * chainLinks)};

/// psi(I)/mu, psi'(I)/mu and psi''(I)/mu of the series at I = Ibar1.
struct Series {
    double value = 0, first = 0, second = 0;
    explicit Series(double I) {
        double power = 1; // I^(i-1)
        double threePower = 1;
        for (int i = 1; i <= 5; ++i) {
            const double c = alpha[i - 1];
            if (i >= 2)
                second += c * i * (i - 1) * power / I; // I^(i-2)
            first += c * i * power;
            value += c * (power * I - threePower * 3);
            power *= I;
            threePower *= 3;
        }
    }
};

/// The invariants the three functions share, for det F > 0.
struct Kinematics {
    double J, lnJ, a, I1, Ibar;
    Mat3 G;  ///< F^-T
    Mat3 dI; ///< dIbar1/dF
    explicit Kinematics(const Mat3& F) {
        J = F.determinant();
        lnJ = std::log(J);
        const double cbrtJ = std::cbrt(J);
        a = 1 / (cbrtJ * cbrtJ);
        I1 = F.squaredNorm();
        Ibar = a * I1;
        G = F.inverse().transpose();
        dI = a * (2 * F - (2.0 / 3) * I1 * G);
    }
};

} // namespace

std::string ArrudaBoyce::validate(std::span<const double> p) {
    if (auto e = parameters::checkShape(name, "[mu k0] (Pa)", parameterCount, p); !e.empty())
        return e;
    if (auto e =
            parameters::checkAbove(name, "mu (ParameterSet[0], chain modulus)", p[0], 0, true, "a solid resists shear");
        !e.empty())
        return e;
    return parameters::checkAbove(name, "k0 (ParameterSet[1], bulk modulus)", p[1], 0, true,
                                  "with k0 = 0 nothing resists a change of volume");
}

ArrudaBoyce ArrudaBoyce::fromParameters(std::span<const double> p) {
    return ArrudaBoyce{p[0], p[1]};
}

double ArrudaBoyce::shearModulus() const {
    return 2 * mu * Series(3).first;
}

double ArrudaBoyce::energy(const Mat3& F) const {
    if (!(F.determinant() > 0))
        return std::numeric_limits<double>::infinity();
    const Kinematics k(F);
    return mu * Series(k.Ibar).value + 0.5 * k0 * k.lnJ * k.lnJ;
}

Mat3 ArrudaBoyce::stress(const Mat3& F) const {
    if (!(F.determinant() > 0))
        return Mat3::Constant(nan);
    const Kinematics k(F);
    return mu * Series(k.Ibar).first * k.dI + k0 * k.lnJ * k.G;
}

Mat9 ArrudaBoyce::tangent(const Mat3& F) const {
    if (!(F.determinant() > 0))
        return Mat9::Constant(nan);
    const Kinematics k(F);
    const Series s(k.Ibar);
    const auto f = vec(F);
    const auto g = vec(k.G);
    const auto d = vec(k.dI);
    const Mat9 T = transposedSandwich(k.G, k.G);
    const Mat9 gg = g * g.transpose();
    const Mat9 fg = f * g.transpose();
    // The second derivative of Ibar1.
    Mat9 dd = k.a * (-(4.0 / 3) * (fg + fg.transpose()) + (4.0 / 9) * k.I1 * gg + (2.0 / 3) * k.I1 * T);
    dd.diagonal().array() += 2 * k.a;
    Mat9 A = (mu * s.first) * dd;
    A.noalias() += (mu * s.second) * d * d.transpose();
    A += k0 * (gg - k.lnJ * T);
    return A;
}

} // namespace flexgraph::fem
