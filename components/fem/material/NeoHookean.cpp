#include "components/fem/material/NeoHookean.h"

#include <cmath>
#include <limits>

#include "components/fem/material/MaterialParameters.h"

namespace flexgraph::fem {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
} // namespace

std::string NeoHookean::validate(std::span<const double> p) {
    if (auto e = parameters::checkMuLambda(name, p); !e.empty())
        return e;
    return parameters::checkAbove(name, "lambda (ParameterSet[1], first Lame parameter)", p[1], 0, false,
                                  "with lambda < 0 the energy has no lower bound as det F -> 0");
}

NeoHookean NeoHookean::fromParameters(std::span<const double> p) {
    return NeoHookean{p[0], p[1]};
}

double NeoHookean::energy(const Mat3& F) const {
    const double J = F.determinant();
    if (!(J > 0))
        return std::numeric_limits<double>::infinity();
    const double lnJ = std::log(J);
    return 0.5 * mu * (F.squaredNorm() - 3) - mu * lnJ + 0.5 * lambda * lnJ * lnJ;
}

Mat3 NeoHookean::stress(const Mat3& F) const {
    const double J = F.determinant();
    if (!(J > 0))
        return Mat3::Constant(nan);
    const Mat3 G = F.inverse().transpose();
    return mu * F + (lambda * std::log(J) - mu) * G;
}

Mat9 NeoHookean::tangent(const Mat3& F) const {
    const double J = F.determinant();
    if (!(J > 0))
        return Mat9::Constant(nan);
    const Mat3 G = F.inverse().transpose();
    const auto g = vec(G);
    Mat9 A = (mu - lambda * std::log(J)) * transposedSandwich(G, G);
    A.noalias() += lambda * g * g.transpose();
    A.diagonal().array() += mu;
    return A;
}

} // namespace flexgraph::fem
