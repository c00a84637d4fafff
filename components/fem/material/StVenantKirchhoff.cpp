#include "components/fem/material/StVenantKirchhoff.h"

#include <cmath>
#include <limits>

#include "components/fem/material/MaterialParameters.h"

namespace flexgraph::fem {

namespace {

/// Green-Lagrange strain E = (F^T F - I) / 2.
Mat3 greenStrain(const Mat3& F) {
    Mat3 E;
    E.noalias() = 0.5 * F.transpose() * F;
    E.diagonal().array() -= 0.5;
    return E;
}

} // namespace

std::string StVenantKirchhoff::validate(std::span<const double> p) {
    if (auto e = parameters::checkMuLambda(name, p); !e.empty())
        return e;
    return parameters::checkAbove(name, "lambda + 2 mu / 3 (the bulk modulus)", p[1] + 2 * p[0] / 3, 0, true,
                                  "a solid resists a change of volume");
}

StVenantKirchhoff StVenantKirchhoff::fromParameters(std::span<const double> p) {
    return StVenantKirchhoff{p[0], p[1]};
}

double StVenantKirchhoff::energy(const Mat3& F) const {
    if (!(F.determinant() > 0))
        return std::numeric_limits<double>::infinity();
    const Mat3 E = greenStrain(F);
    const double trE = E.trace();
    return 0.5 * lambda * trE * trE + mu * E.squaredNorm(); // E is symmetric: tr(E^2) = |E|^2
}

Mat3 StVenantKirchhoff::stress(const Mat3& F) const {
    Mat3 S = 2 * mu * greenStrain(F);
    S.diagonal().array() += lambda * 0.5 * (F.squaredNorm() - 3);
    return F * S;
}

Mat9 StVenantKirchhoff::tangent(const Mat3& F) const {
    Mat3 S = 2 * mu * greenStrain(F);
    S.diagonal().array() += lambda * 0.5 * (F.squaredNorm() - 3);
    const auto f = vec(F);
    Mat9 A = rightProduct(S) + mu * (transposedSandwich(F, F) + leftProduct(F * F.transpose()));
    A.noalias() += lambda * f * f.transpose();
    return A;
}

} // namespace flexgraph::fem
